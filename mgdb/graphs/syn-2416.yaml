id: syn-2416
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26318185495809315, volume: 0.24868141383925055,
  height: 0.46794871794871784}
- {id: 1, label: BODY_ARM, length: 0.0970190939398226, volume: 0.18420845469574118,
  height: 0.6730769230769231}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.12173786050237899, volume: 0.2065653782571046,
  height: 0.8846153846153845}
- {id: 3, label: LEG_A, length: 0.30153093474730597, volume: 0.2604109265527828, height: 0.2764423076923077}
- {id: 4, label: ARM_A, length: 0.21653025585239935, volume: 0.10013382665512083,
  height: 0.8169070512820513}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
