id: syn-3847
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 180
nodes:
- {id: 0, label: UNLABELED, length: 0.03303723248736125, volume: 0.0014197212183789363,
  height: 0.5684210526315789}
- {id: 1, label: ARM_A, length: 0.18643116251148928, volume: 0.09228187919463086,
  height: 0.7383603238866396}
- {id: 2, label: BODY_LEGS, length: 0.1848953189121545, volume: 0.4548270521424883,
  height: 0.6644736842105263}
- {id: 3, label: HEAD_UPARM, length: 0.08490067381490518, volume: 0.15487867836861122,
  height: 0.9210526315789475}
- {id: 4, label: LEG_A, length: 0.2605515998627157, volume: 0.14623128549303044, height: 0.23751686909581637}
- {id: 5, label: LEG_B, length: 0.25018401241137406, volume: 0.15036138358286008,
  height: 0.25269905533063425}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
