id: syn-2873
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2815701799264338, volume: 0.24709519241019076, height: 0.4322165158555472}
- {id: 1, label: ARM_A, length: 0.20386665736016446, volume: 0.10126852147958638,
  height: 0.8496168582375478}
- {id: 2, label: BODY_ARM, length: 0.10485790762830724, volume: 0.24229826244536828,
  height: 0.6604938271604938}
- {id: 3, label: HEAD_UPARM, length: 0.09387048103441163, volume: 0.15851188572646838,
  height: 0.8505747126436781}
- {id: 4, label: LEG_A, length: 0.31583477405068283, volume: 0.2508261379383861, height: 0.25511458107424273}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
