id: syn-1081
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08053778336324867, volume: 0.022072348252605765,
  height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.08586639313434309, volume: 0.09100464220022773,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.08072846694635294, volume: 0.04423228518875362,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.19913086384507672, volume: 0.2311465358675659, height: 0.4053086419753087}
- {id: 4, label: HEAD, length: 0.07365601478672111, volume: 0.07996846807392485, height: 0.8791111111111113}
- {id: 5, label: BODY, length: 0.07175028369802182, volume: 0.17614084260313567, height: 0.6669629629629629}
- {id: 6, label: LEG_A, length: 0.2213303564370776, volume: 0.25067881229745115, height: 0.26824691358024677}
- {id: 7, label: ARM_A, length: 0.14998320174436144, volume: 0.10291670316195148,
  height: 0.7333333333333334}
- {id: 8, label: UNLABELED, length: 0.018705974159037745, volume: 0.00096347551896295,
  height: 0.5666666666666667}
- {id: 9, label: UNLABELED, length: 0.01831066188575876, volume: 0.0008758868354208637,
  height: 0.5666666666666667}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
