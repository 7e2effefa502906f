id: syn-2822
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1915086312358793, volume: 0.10441312622158216, height: 0.7989672364672366}
- {id: 1, label: LEG_B, length: 0.23013488319122685, volume: 0.26293591194321575,
  height: 0.21829710144927536}
- {id: 2, label: BODY, length: 0.06509952297323864, volume: 0.17066145458286186, height: 0.5291666666666667}
- {id: 3, label: HEAD, length: 0.08038655125578469, volume: 0.11449439358090734, height: 0.7765522875816994}
- {id: 4, label: LEG_A, length: 0.23886421681418427, volume: 0.2519288139080342, height: 0.21799516908212557}
- {id: 5, label: ARM_A, length: 0.19400619452968612, volume: 0.09556629976339884,
  height: 0.6047794117647058}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
