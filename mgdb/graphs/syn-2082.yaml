id: syn-2082
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.20621513354919602, volume: 0.11271510516252391,
  height: 0.9024691358024689}
- {id: 1, label: LEG_B, length: 0.2705386781877249, volume: 0.25334608030592737, height: 0.27137254901960783}
- {id: 2, label: BODY, length: 0.08342899091457784, volume: 0.17877629063097517, height: 0.7005555555555555}
- {id: 3, label: HEAD_UPARM, length: 0.2091452516238194, volume: 0.22007648183556405,
  height: 0.9475783475783478}
- {id: 4, label: LEG_A, length: 0.23067194572468191, volume: 0.23508604206500958,
  height: 0.46515151515151515}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
