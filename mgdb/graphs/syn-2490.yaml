id: syn-2490
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.2397294673608013, volume: 0.10003150598613737, height: 0.8332225913621263}
- {id: 1, label: ARM_A, length: 0.11005743444701295, volume: 0.21636735979836166,
  height: 0.6158230734154128}
- {id: 2, label: HEAD_UPARM, length: 0.10810487081705521, volume: 0.1850189035916824,
  height: 0.808139534883721}
- {id: 3, label: LEG_B, length: 0.25591677384818234, volume: 0.2449590422180214, height: 0.4242248062015504}
- {id: 4, label: LEG_A, length: 0.2861914535269482, volume: 0.2536231884057971, height: 0.24501072076529765}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
