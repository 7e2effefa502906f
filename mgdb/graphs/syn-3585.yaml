id: syn-3585
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16262876080987748, volume: 0.10855478271208609,
  height: 0.7462277091906719}
- {id: 1, label: LEG_B, length: 0.262036611787715, volume: 0.24564532429700967, height: 0.2503832808843701}
- {id: 2, label: BODY, length: 0.07972045264591117, volume: 0.1624160275845669, height: 0.6484053497942387}
- {id: 3, label: HEAD, length: 0.10293802580494142, volume: 0.1378633850543963, height: 0.8820987654320988}
- {id: 4, label: ARM_A, length: 0.16017291506071937, volume: 0.11206230307353904,
  height: 0.6666666666666667}
- {id: 5, label: LEG_A, length: 0.23250323389083571, volume: 0.233458177278402, height: 0.2725194330132602}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
