id: syn-4584
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.18804016332540627, volume: 0.10398538113470239,
  height: 0.7800324675324675}
- {id: 1, label: BODY_LEGS, length: 0.1014979736636405, volume: 0.310911938739993,
  height: 0.6294372294372295}
- {id: 2, label: LEG_B, length: 0.20471977903118602, volume: 0.17838496345283675,
  height: 0.2598572598572598}
- {id: 3, label: BODY, length: 0.01411204326761047, volume: 0.010355029585798816,
  height: 0.7662337662337662}
- {id: 4, label: HEAD, length: 0.09396495793558306, volume: 0.12652279846849981, height: 0.8896103896103894}
- {id: 5, label: ARM_A, length: 0.15417927516890031, volume: 0.0918029933867038, height: 0.7877056277056277}
- {id: 6, label: LEG_A, length: 0.21893916419240705, volume: 0.17768882701009397,
  height: 0.24686424686424682}
- {id: 7, label: UNLABELED, length: 0.024546643415266377, volume: 0.00034806822137138876,
  height: 0.7976190476190476}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
