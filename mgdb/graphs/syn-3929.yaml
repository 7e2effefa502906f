id: syn-3929
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2760
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2760
nodes:
- {id: 0, label: LEG_B, length: 0.21702584373296785, volume: 0.20933660933660933,
  height: 0.3809009009009009}
- {id: 1, label: LEG_A, length: 0.2397445415073922, volume: 0.24287469287469288, height: 0.3695934959349593}
- {id: 2, label: BODY, length: 0.08676899290110743, volume: 0.18427518427518427, height: 0.8302564102564103}
- {id: 3, label: LOWBODY, length: 0.0673228546188854, volume: 0.03722358722358722,
  height: 0.7618181818181817}
- {id: 4, label: ARM_A, length: 0.16690964633778194, volume: 0.10319410319410319,
  height: 0.7725925925925925}
- {id: 5, label: ARM_B, length: 0.13223443883462616, volume: 0.09017199017199018,
  height: 0.7504761904761904}
- {id: 6, label: HEAD, length: 0.08999368206723904, volume: 0.13292383292383295, height: 0.9386666666666669}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
