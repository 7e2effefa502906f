id: syn-3579
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03133929239395624, volume: 0.0025187406296851575,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.166581182849111, volume: 0.10272863568215893, height: 0.856224279835391}
- {id: 2, label: UNLABELED, length: 0.020924947996955046, volume: 0.0010194902548725639,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2404476753430414, volume: 0.23874062968515744, height: 0.2505446623093681}
- {id: 4, label: BODY, length: 0.06988039023016303, volume: 0.17733133433283357, height: 0.6543209876543209}
- {id: 5, label: UNLABELED, length: 0.012231763866644176, volume: 0.003538230884557721,
  height: 0.7654320987654322}
- {id: 6, label: HEAD, length: 0.0857075218073968, volume: 0.12683658170914544, height: 0.888888888888889}
- {id: 7, label: LEG_A, length: 0.22052283197791206, volume: 0.2385607196401799, height: 0.27858293075684387}
- {id: 8, label: ARM_A, length: 0.15236439353482018, volume: 0.1087256371814093, height: 0.6946502057613168}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
