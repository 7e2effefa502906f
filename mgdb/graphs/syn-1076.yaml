id: syn-1076
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019350060762191618, volume: 0.003492229788720098,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.14310804210360376, volume: 0.10459228217216693,
  height: 0.7010135135135135}
- {id: 2, label: UNLABELED, length: 0.019991222410972235, volume: 0.000611140213026017,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.2126993151876225, volume: 0.2329317269076305, height: 0.41078578578578584}
- {id: 4, label: BODY, length: 0.07474203747187926, volume: 0.17653221581980094, height: 0.6759759759759758}
- {id: 5, label: HEAD, length: 0.08944369377160484, volume: 0.1251091321808975, height: 0.897804054054054}
- {id: 6, label: ARM_A, length: 0.16469631473621266, volume: 0.10459228217216693,
  height: 0.7442084942084943}
- {id: 7, label: LEG_A, length: 0.23640934208444583, volume: 0.250305570106513, height: 0.27187187187187173}
- {id: 8, label: UNLABELED, length: 0.01999122241097225, volume: 0.0009603631918980269,
  height: 0.5743243243243243}
- {id: 9, label: UNLABELED, length: 0.019568749060495123, volume: 0.0008730574471800245,
  height: 0.5743243243243243}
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
- [6, 8]
- [6, 9]
- [8, 9]
