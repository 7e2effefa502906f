id: syn-1241
topology: ARM*2+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03316793278538308, volume: 0.000732064421669107,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.2254780885707955, volume: 0.12106515373352857, height: 0.8307915758896152}
- {id: 2, label: LEG_B, length: 0.24923407660269561, volume: 0.23883601756954614,
  height: 0.412388997184319}
- {id: 3, label: ARM_A, length: 0.08866157252997908, volume: 0.1799963396778917, height: 0.6228689006466784}
- {id: 4, label: HEAD_UPARM, length: 0.10874892285579912, volume: 0.18466325036603223,
  height: 0.808641975308642}
- {id: 5, label: LEG_A, length: 0.2947094066553476, volume: 0.2747071742313324, height: 0.2545178028269815}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
