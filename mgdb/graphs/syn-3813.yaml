id: syn-3813
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1920
nodes:
- {id: 0, label: ARM_A, length: 0.14975821798538994, volume: 0.10565079365079365,
  height: 0.6571717171717171}
- {id: 1, label: LEG_A, length: 0.292981645400262, volume: 0.2542222222222222, height: 0.2637333333333334}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.10936870863286251, volume: 0.21688888888888888,
  height: 0.8854320987654319}
- {id: 3, label: BODY, length: 0.07847986773206973, volume: 0.10958730158730158, height: 0.6547008547008547}
- {id: 4, label: LEG_B, length: 0.26287459491854037, volume: 0.21942857142857142,
  height: 0.2802962962962963}
- {id: 5, label: ARM_B, length: 0.10653696533087553, volume: 0.09422222222222222,
  height: 0.6555555555555554}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
