id: syn-3261
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.21094721814589124, volume: 0.16571130797290254,
  height: 0.7102507913318725}
- {id: 1, label: LEG_B, length: 0.2567928218140354, volume: 0.20107198689793787, height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.013240691362530145, volume: 0.005285490955110548,
  height: 0.5210210210210209}
- {id: 3, label: BODY, length: 0.02348939680181568, volume: 0.029330752624134593,
  height: 0.7432432432432432}
- {id: 4, label: HEAD_UPARM, length: 0.08756196717314052, volume: 0.16496687262711232,
  height: 0.8851351351351352}
- {id: 5, label: LEG_A, length: 0.24437074328918187, volume: 0.23233827142112704,
  height: 0.27544565842438196}
- {id: 6, label: LOWBODY, length: 0.0744817944169039, volume: 0.12141740489838457,
  height: 0.6216216216216216}
- {id: 7, label: ARM_A, length: 0.08911536699650112, volume: 0.0798779126032904, height: 0.6875993640699523}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
