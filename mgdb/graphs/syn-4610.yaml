id: syn-4610
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2265
nodes:
- {id: 0, label: ARM_A, length: 0.1823018699124253, volume: 0.08942539109506618, height: 0.7745689655172414}
- {id: 1, label: BODY_ARM, length: 0.1252105335984337, volume: 0.2582731648616125,
  height: 0.6999999999999998}
- {id: 2, label: HEAD_UPARM, length: 0.09169443539029025, volume: 0.15734055354993984,
  height: 0.9125000000000001}
- {id: 3, label: LEG_A, length: 0.3026243497709725, volume: 0.226910348977136, height: 0.2659313725490196}
- {id: 4, label: LEG_B, length: 0.29816881132787815, volume: 0.2680505415162455, height: 0.31196808510638296}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
