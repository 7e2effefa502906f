id: syn-0788
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.31292581697680977, volume: 0.25172141325206004,
  height: 0.4558414077291458}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.14969033312341107, volume: 0.27768371147985105,
  height: 0.8698630136986302}
- {id: 2, label: BODY_ARM, length: 0.08007558292040809, volume: 0.1280054182187606,
  height: 0.6636225266362251}
- {id: 3, label: ARM_A, length: 0.10790410859329251, volume: 0.08533694547917374,
  height: 0.7251141552511415}
- {id: 4, label: LEG_A, length: 0.3494041583860787, volume: 0.25725251157015466, height: 0.263285728164772}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
