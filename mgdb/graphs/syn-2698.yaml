id: syn-2698
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16749042240529988, volume: 0.10153236735119357,
  height: 0.5154320987654321}
- {id: 1, label: BODY, length: 0.0754836564014459, volume: 0.17825497758782444, height: 0.46961591220850485}
- {id: 2, label: HEAD, length: 0.08593190211252873, volume: 0.1134160325237152, height: 0.6784676833696444}
- {id: 3, label: LEG_B, length: 0.22071706378183864, volume: 0.25132909413113724,
  height: 0.18994055784179242}
- {id: 4, label: ARM_A, length: 0.1788913600772682, volume: 0.09298446784113415, height: 0.7829520697167757}
- {id: 5, label: LEG_A, length: 0.23596934860779537, volume: 0.2613363911185239, height: 0.19305779209160848}
- {id: 6, label: UNLABELED, length: 0.03551624661382327, volume: 0.0011466694464713852,
  height: 0.9894179894179894}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 6]
