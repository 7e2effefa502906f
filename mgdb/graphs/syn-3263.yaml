id: syn-3263
topology: ARM*2+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_r+hand_on_belly_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_r
  left_arm_pose: hand_on_belly_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.029904485795946695, volume: 0.0009342156481121058,
  height: 0.9934065934065934}
- {id: 1, label: ARM_B, length: 0.21059210407167891, volume: 0.10704554301284545,
  height: 0.8313038313038313}
- {id: 2, label: LEG_B, length: 0.26374396746774625, volume: 0.24445309458933437,
  height: 0.42721770982640545}
- {id: 3, label: ARM_A, length: 0.10024186148585659, volume: 0.22133125729855974,
  height: 0.6314611314611314}
- {id: 4, label: HEAD_UPARM, length: 0.09653845574364345, volume: 0.16963799143635655,
  height: 0.8186813186813187}
- {id: 5, label: LEG_A, length: 0.29897912543512817, volume: 0.25659789801479177,
  height: 0.24431543299467826}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
