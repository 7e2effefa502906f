id: syn-3926
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2670
nodes:
- {id: 0, label: LEG_B, length: 0.20831576529494217, volume: 0.24644234605665646,
  height: 0.5162227602905569}
- {id: 1, label: LEG_A, length: 0.2602057140983611, volume: 0.2766325309216651, height: 0.3739190591490834}
- {id: 2, label: BODY, length: 0.07059222943845421, volume: 0.16198962628009042, height: 0.8149717514124293}
- {id: 3, label: ARM_B, length: 0.1988969962419738, volume: 0.0973533714589706, height: 0.7796610169491526}
- {id: 4, label: UNLABELED, length: 0.012995978895143211, volume: 0.009575741454980715,
  height: 0.864406779661017}
- {id: 5, label: HEAD, length: 0.09233492589609373, volume: 0.11916478255087112, height: 0.9216101694915254}
- {id: 6, label: ARM_A, length: 0.15665839013503177, volume: 0.08884160127676552,
  height: 0.7572881355932203}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
