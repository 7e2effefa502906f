id: syn-1601
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.23938638496452594, volume: 0.23527010477616, height: 0.496395097332372}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.1213887992914288, volume: 0.199618995781739,
  height: 0.8835616438356165}
- {id: 2, label: BODY_ARM, length: 0.0726798514759018, volume: 0.13961083140563343,
  height: 0.6986301369863014}
- {id: 3, label: LEG_A, length: 0.3268724393776477, volume: 0.3114709484283576, height: 0.2847734457323498}
- {id: 4, label: ARM_A, length: 0.23967252489049573, volume: 0.11402911960810994,
  height: 0.8555772994129157}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
