id: syn-1025
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.022924736342680142, volume: 0.0011404509167470833,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.022440269211436565, volume: 0.0009649969295552242,
  height: 0.5743243243243243}
- {id: 2, label: ARM_B, length: 0.17162296535574234, volume: 0.09255197824370559,
  height: 0.7422037422037422}
- {id: 3, label: BODY, length: 0.048543341477572256, volume: 0.0788665672427406, height: 0.7432432432432432}
- {id: 4, label: HEAD_UPARM, length: 0.0931731012598613, volume: 0.16431265900517592,
  height: 0.8986486486486487}
- {id: 5, label: LOWBODY, length: 0.03800521914486927, volume: 0.05316255811913326,
  height: 0.6486486486486487}
- {id: 6, label: LEG_A, length: 0.21637994663106613, volume: 0.20133345030265817,
  height: 0.44633204633204643}
- {id: 7, label: BODY_LEGS, length: 0.29987739282308684, volume: 0.3204667076059303,
  height: 0.29757308328736903}
- {id: 8, label: ARM_A, length: 0.08703302775368517, volume: 0.08720063163435389,
  height: 0.7036036036036035}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
