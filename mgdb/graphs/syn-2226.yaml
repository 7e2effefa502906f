id: syn-2226
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1788807532980869, volume: 0.12946677833612505, height: 0.5876418663303908}
- {id: 1, label: LEG_B, length: 0.15131379182511934, volume: 0.0894751535455053, height: 0.19672131147540986}
- {id: 2, label: LEG_A, length: 0.08343001828587547, volume: 0.15696538246789501,
  height: 0.4300126103404791}
- {id: 3, label: BODY, length: 0.0648878842719982, volume: 0.11487995533221664, height: 0.5901639344262295}
- {id: 4, label: UNLABELED, length: 0.015529463928375823, volume: 0.009422110552763818,
  height: 0.7049180327868853}
- {id: 5, label: LEG_A, length: 0.24486173372756764, volume: 0.26682021217197094,
  height: 0.27825711820534943}
- {id: 6, label: HEAD, length: 0.10387854343035774, volume: 0.13637632607481853, height: 0.8606557377049181}
- {id: 7, label: ARM_A, length: 0.15721781123261896, volume: 0.09659408151870462,
  height: 0.6489071038251366}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
