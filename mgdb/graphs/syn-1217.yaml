id: syn-1217
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03329641169842842, volume: 0.0007291951508522469,
  height: 0.9876543209876543}
- {id: 1, label: ARM_A, length: 0.22247790963428743, volume: 0.10801203171998908,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.2501995067807827, volume: 0.23817336614711512, height: 0.412388997184319}
- {id: 3, label: BODY_ARM, length: 0.09261462051637825, volume: 0.19989062072737218,
  height: 0.6290809327846365}
- {id: 4, label: HEAD_UPARM, length: 0.10556056183481984, volume: 0.17983775407893537,
  height: 0.8148148148148149}
- {id: 5, label: LEG_A, length: 0.29585098953530337, volume: 0.27335703217573604,
  height: 0.2545178028269815}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
