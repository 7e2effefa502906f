id: syn-1459
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.031822764375890725, volume: 0.0010569427929713303,
  height: 0.5666666666666665}
- {id: 1, label: ARM_A, length: 0.20199009018052766, volume: 0.10080591887964063,
  height: 0.7337164750957855}
- {id: 2, label: LEG_B, length: 0.26961230671964037, volume: 0.24217201743955605,
  height: 0.398686679174484}
- {id: 3, label: BODY_ARM, length: 0.09952005810249351, volume: 0.2457391993658343,
  height: 0.6799899446958271}
- {id: 4, label: LEG_A, length: 0.2953895398276106, volume: 0.2503633240850839, height: 0.26018099547511314}
- {id: 5, label: HEAD_UPARM, length: 0.10166524079383706, volume: 0.1598625974369137,
  height: 0.8971845148315737}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
