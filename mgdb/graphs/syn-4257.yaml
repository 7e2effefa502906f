id: syn-4257
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_B, length: 0.13174226144488455, volume: 0.10053653551354115,
  height: 0.7307936507936509}
- {id: 1, label: LOWBODY, length: 0.08101767175042504, volume: 0.17437404190086872,
  height: 0.6533333333333333}
- {id: 2, label: LEG_B, length: 0.261012003469488, volume: 0.23071027082268783, height: 0.2744927536231883}
- {id: 3, label: HEAD, length: 0.1027109365332493, volume: 0.15776699029126218, height: 0.8928104575163398}
- {id: 4, label: BODY, length: 0.017208523213470002, volume: 0.011624936126724581,
  height: 0.7614814814814813}
- {id: 5, label: LEG_A, length: 0.2597126107258025, volume: 0.22956055186509966, height: 0.2681481481481481}
- {id: 6, label: ARM_A, length: 0.1465959928626805, volume: 0.09542667347981607, height: 0.6457407407407407}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
