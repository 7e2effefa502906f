id: syn-1232
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021720266134378618, volume: 0.003473126682295737,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.1710711371144991, volume: 0.12034383954154727, height: 0.708549896049896}
- {id: 2, label: UNLABELED, length: 0.022439964217905187, volume: 0.0006077971694017539,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.24373206720661003, volume: 0.23825649040548752,
  height: 0.41453615777940106}
- {id: 4, label: BODY, length: 0.08679274501445737, volume: 0.15472779369627507, height: 0.6632882882882885}
- {id: 5, label: LEG_A, length: 0.2594456862008005, volume: 0.2332204567161587, height: 0.27177177177177164}
- {id: 6, label: HEAD_UPARM, length: 0.1011843253609172, volume: 0.17053052010072067,
  height: 0.891295707472178}
- {id: 7, label: ARM_A, length: 0.09361380875043207, volume: 0.07883997568811321,
  height: 0.7174227799227799}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
