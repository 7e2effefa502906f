id: syn-1990
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16458712619122828, volume: 0.10571957517295139,
  height: 0.8018018018018017}
- {id: 1, label: BODY, length: 0.0584200732431878, volume: 0.12286855695215824, height: 0.7039312039312039}
- {id: 2, label: HEAD, length: 0.08427188484044133, volume: 0.12510961707103185, height: 0.897804054054054}
- {id: 3, label: LEG_B, length: 0.2809430167671063, volume: 0.32319984410016567, height: 0.28837327893931664}
- {id: 4, label: ARM_A, length: 0.19480225749193852, volume: 0.09889895741985776,
  height: 0.8562312312312311}
- {id: 5, label: LEG_A, length: 0.21697564146609774, volume: 0.22420344928383515,
  height: 0.4678249678249678}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
