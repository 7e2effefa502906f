id: syn-4694
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1005
nodes:
- {id: 0, label: LEG_A, length: 0.22683261518366865, volume: 0.15868488214982737,
  height: 0.2354430379746835}
- {id: 1, label: LEG_B, length: 0.24120358818061258, volume: 0.16791773007055996,
  height: 0.21842802472770084}
- {id: 2, label: BODY_LEGS, length: 0.14103830200655973, volume: 0.28366611619876897,
  height: 0.6265822784810127}
- {id: 3, label: ARM_A, length: 0.1660494121318046, volume: 0.11822549166791772, height: 0.6910454758556024}
- {id: 4, label: UNLABELED, length: 0.016926099491970437, volume: 0.008932592703798228,
  height: 0.7862165963431785}
- {id: 5, label: HEAD_UPARM, length: 0.09690970186909782, volume: 0.18172947004954212,
  height: 0.9045358649789029}
- {id: 6, label: ARM_B, length: 0.11104028113628622, volume: 0.08084371715958566,
  height: 0.7344254157359146}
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
