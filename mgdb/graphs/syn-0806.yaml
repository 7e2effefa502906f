id: syn-0806
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.1676588614497087, volume: 0.10458839406207829, height: 0.7696551724137931}
- {id: 1, label: LEG_B, length: 0.22439743216446545, volume: 0.2458389563652722, height: 0.44166666666666665}
- {id: 2, label: BODY, length: 0.0713193145066343, volume: 0.15654520917678813, height: 0.6609523809523808}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2771078850990467, volume: 0.23279352226720648,
  height: 0.8913043478260869}
- {id: 4, label: LEG_A, length: 0.2595165067801449, volume: 0.260233918128655, height: 0.26277777777777783}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
