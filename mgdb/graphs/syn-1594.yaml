id: syn-1594
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.0255284296064166, volume: 0.0005190086933956143,
  height: 0.9894179894179893}
- {id: 1, label: ARM_B, length: 0.17616212029966513, volume: 0.10003892565200466,
  height: 0.7842635261990102}
- {id: 2, label: UNLABELED, length: 0.01443778901880083, volume: 0.00869339561437654,
  height: 0.652557319223986}
- {id: 3, label: BODY, length: 0.06737426616794269, volume: 0.17192162968729724, height: 0.5396825396825397}
- {id: 4, label: HEAD, length: 0.0761113882323881, volume: 0.11275463864019722, height: 0.7849584278155706}
- {id: 5, label: LEG_B, length: 0.22518565492642031, volume: 0.2728688205527442, height: 0.23393801965230535}
- {id: 6, label: LEG_A, length: 0.22434970863355222, volume: 0.24782665109640584,
  height: 0.22335600907029476}
- {id: 7, label: ARM_A, length: 0.19085064311481395, volume: 0.08537693006357855,
  height: 0.7329512051734273}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
