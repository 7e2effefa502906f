id: syn-0669
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26748666806878196, volume: 0.23151088929219601,
  height: 0.38702865761689303}
- {id: 1, label: BODY_ARM, length: 0.09194083120946377, volume: 0.19566696914700543,
  height: 0.5882352941176471}
- {id: 2, label: HEAD_UPARM, length: 0.1057571525590035, volume: 0.18636569872958259,
  height: 0.7647058823529412}
- {id: 3, label: LEG_A, length: 0.32183047205980503, volume: 0.2828947368421053, height: 0.23721488595438175}
- {id: 4, label: ARM_A, length: 0.2129848761029457, volume: 0.10356170598911071, height: 0.8352941176470589}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
