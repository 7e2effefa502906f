id: syn-3913
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2280
nodes:
- {id: 0, label: ARM_A, length: 0.18279512822437538, volume: 0.07997302764666217,
  height: 0.7488}
- {id: 1, label: BODY_ARM, length: 0.11389563986370173, volume: 0.2768712070128118,
  height: 0.6995061728395062}
- {id: 2, label: HEAD_UPARM, length: 0.10110036064186485, volume: 0.15751854349291974,
  height: 0.9066666666666666}
- {id: 3, label: LEG_A, length: 0.30833516165366426, volume: 0.25151719487525287,
  height: 0.2693144208037823}
- {id: 4, label: LEG_B, length: 0.2938737096163938, volume: 0.23412002697235335, height: 0.30137566137566135}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
