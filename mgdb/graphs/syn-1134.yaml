id: syn-1134
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01957104428348485, volume: 0.00342085008124519,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.14915124039871766, volume: 0.10835542632344136,
  height: 0.7043243243243243}
- {id: 2, label: UNLABELED, length: 0.020219528191384287, volume: 0.0005986487642179082,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.21837405690071057, volume: 0.22842726417514753,
  height: 0.4104104104104105}
- {id: 4, label: BODY, length: 0.07453142958956602, volume: 0.17762764046865645, height: 0.6759759759759758}
- {id: 5, label: HEAD, length: 0.08685602831743477, volume: 0.1291370905670059, height: 0.897804054054054}
- {id: 6, label: LEG_A, length: 0.23910920796716775, volume: 0.24681433336184042,
  height: 0.27187187187187173}
- {id: 7, label: ARM_A, length: 0.14872394227534766, volume: 0.10185581116907552,
  height: 0.7043243243243243}
- {id: 8, label: UNLABELED, length: 0.020219528191384287, volume: 0.0006841700162490379,
  height: 0.5337837837837838}
- {id: 9, label: UNLABELED, length: 0.023243993884802163, volume: 0.0030787650731206708,
  height: 0.5270270270270271}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
