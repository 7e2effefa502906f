id: syn-3593
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03136081843432569, volume: 0.0025237351279894242,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.16903508628342784, volume: 0.10371349597404157,
  height: 0.8566100823045268}
- {id: 2, label: UNLABELED, length: 0.02093932072974202, volume: 0.001021511837519529,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.24172337828738194, volume: 0.2427592837399351, height: 0.2503832808843701}
- {id: 4, label: BODY, length: 0.07642436656496067, volume: 0.1650042062252133, height: 0.654563059791818}
- {id: 5, label: ARM_A, length: 0.14863921926295978, volume: 0.11080398990505948,
  height: 0.6671075837742505}
- {id: 6, label: HEAD, length: 0.09487139369342495, volume: 0.13832472058646794, height: 0.8882391163092918}
- {id: 7, label: LEG_A, length: 0.21700641674377708, volume: 0.23584905660377356,
  height: 0.2725194330132602}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
