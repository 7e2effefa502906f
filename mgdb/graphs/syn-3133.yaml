id: syn-3133
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25367955707717693, volume: 0.21482334869431643,
  height: 0.4610068179695526}
- {id: 1, label: BODY_ARM, length: 0.10587535258702596, volume: 0.22043010752688172,
  height: 0.6923248549754574}
- {id: 2, label: LEG_A, length: 0.33121443891972624, volume: 0.295852534562212, height: 0.2842799770510614}
- {id: 3, label: HEAD_UPARM, length: 0.10080378999484925, volume: 0.17319508448540707,
  height: 0.8975903614457832}
- {id: 4, label: ARM_A, length: 0.20842686142122172, volume: 0.09569892473118279,
  height: 0.7445783132530119}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
