id: syn-3890
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1560
nodes:
- {id: 0, label: LEG_B, length: 0.3251929278511421, volume: 0.26869070208728657, height: 0.2575056689342404}
- {id: 1, label: BODY_ARM, length: 0.09444008798302503, volume: 0.22492093611638206,
  height: 0.6797037037037037}
- {id: 2, label: LEG_A, length: 0.2998856894570757, volume: 0.2605945604048071, height: 0.3048677248677249}
- {id: 3, label: HEAD_UPARM, length: 0.11607534654331282, volume: 0.160404807084124,
  height: 0.8928104575163398}
- {id: 4, label: ARM_A, length: 0.1644059481654444, volume: 0.08538899430740039, height: 0.676135265700483}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
