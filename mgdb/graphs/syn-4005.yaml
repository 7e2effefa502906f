id: syn-4005
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_B, length: 0.22114678275159225, volume: 0.24986263736263734,
  height: 0.44259259259259265}
- {id: 1, label: LEG_A, length: 0.2634118578399244, volume: 0.2634615384615384, height: 0.29666666666666663}
- {id: 2, label: LOWBODY, length: 0.05229075275931514, volume: 0.11304945054945055,
  height: 0.705952380952381}
- {id: 3, label: BODY, length: 0.031207283768401456, volume: 0.04532967032967033,
  height: 0.7866666666666668}
- {id: 4, label: ARM_A, length: 0.21096284128098447, volume: 0.12348901098901098,
  height: 0.7165178571428572}
- {id: 5, label: ARM_B, length: 0.13788192418556114, volume: 0.07568681318681318,
  height: 0.7190476190476194}
- {id: 6, label: HEAD, length: 0.08309855741422117, volume: 0.1291208791208791, height: 0.9135531135531136}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
