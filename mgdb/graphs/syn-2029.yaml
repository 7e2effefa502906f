id: syn-2029
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.22298869609656505, volume: 0.09730567939523162,
  height: 0.8752941176470587}
- {id: 1, label: BODY_ARM, length: 0.1077695951071721, volume: 0.25470052335723975,
  height: 0.6666666666666666}
- {id: 2, label: HEAD_UPARM, length: 0.1022834088537093, volume: 0.17861988757511144,
  height: 0.8933333333333332}
- {id: 3, label: LEG_B, length: 0.31472183690661765, volume: 0.24956386896685404,
  height: 0.26305555555555554}
- {id: 4, label: LEG_A, length: 0.25223646303593583, volume: 0.2198100407055631, height: 0.2933333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
