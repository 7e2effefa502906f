id: syn-3531
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.10275443490410516, volume: 0.09406029969308538,
  height: 0.8350762527233114}
- {id: 1, label: UNLABELED, length: 0.030532025420814096, volume: 0.0031895047240777514,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.17068799210148417, volume: 0.14142143587891917,
  height: 0.9288350634371395}
- {id: 3, label: LEG_B, length: 0.22974179930739025, volume: 0.2416200276824938, height: 0.388782489740082}
- {id: 4, label: LOWBODY, length: 0.07272358927613777, volume: 0.17169164109044954,
  height: 0.6475201845444061}
- {id: 5, label: BODY, length: 0.015926122664022536, volume: 0.01480411626647409,
  height: 0.7647058823529412}
- {id: 6, label: LEG_A, length: 0.23922523895125303, volume: 0.24198110368899317,
  height: 0.2602076124567474}
- {id: 7, label: ARM_A, length: 0.13840879737479309, volume: 0.091231870975507, height: 0.7386123680241327}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
