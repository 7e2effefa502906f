id: syn-1138
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18193548708210522, volume: 0.10735215769845498,
  height: 0.7781168265039233}
- {id: 1, label: HEAD, length: 0.09037513114039061, volume: 0.12821878884745158, height: 0.897804054054054}
- {id: 2, label: BODY, length: 0.07635713433323738, volume: 0.15885277925768068, height: 0.6765765765765764}
- {id: 3, label: LEG_B, length: 0.25404533849445093, volume: 0.27588350204226597,
  height: 0.2846463484761356}
- {id: 4, label: LEG_A, length: 0.20613584048922423, volume: 0.21985437755283252,
  height: 0.4512802275960172}
- {id: 5, label: ARM_A, length: 0.15080398721166038, volume: 0.10655301012253594,
  height: 0.7043243243243243}
- {id: 6, label: UNLABELED, length: 0.02050231740867961, volume: 0.000621559225714793,
  height: 0.5337837837837838}
- {id: 7, label: UNLABELED, length: 0.019844763840251616, volume: 0.0026638252530633987,
  height: 0.5270270270270271}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [5, 6]
- [5, 7]
- [6, 7]
