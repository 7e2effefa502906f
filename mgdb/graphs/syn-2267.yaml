id: syn-2267
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.2951794594067203, volume: 0.2533149382999923, height: 0.4039479039479039}
- {id: 1, label: HEAD_UPARM, length: 0.11160624310405635, volume: 0.1903119491070744,
  height: 0.8846153846153845}
- {id: 2, label: BODY_ARM, length: 0.09233716880258122, volume: 0.2045680999463478,
  height: 0.6725427350427351}
- {id: 3, label: ARM_A, length: 0.21856785248648392, volume: 0.11205641143557905,
  height: 0.8423831070889894}
- {id: 4, label: LEG_A, length: 0.2823092762001582, volume: 0.23974860121100636, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
