id: syn-1097
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03718129401662512, volume: 0.003502320287190264,
  height: 0.8302521008403362}
- {id: 1, label: ARM_B, length: 0.15089347415461557, volume: 0.09946589615620349,
  height: 0.7599128540305011}
- {id: 2, label: UNLABELED, length: 0.019087639970269438, volume: 0.0007004640574380527,
  height: 0.8235294117647058}
- {id: 3, label: BODY, length: 0.06816041738584137, volume: 0.1893879695298135, height: 0.5705882352941176}
- {id: 4, label: LEG_B, length: 0.2381524399750354, volume: 0.24113475177304963, height: 0.22046035805626593}
- {id: 5, label: UNLABELED, length: 0.013202945062468168, volume: 0.005165922423605638,
  height: 0.6705882352941176}
- {id: 6, label: HEAD, length: 0.08064337614714961, volume: 0.1236319061378163, height: 0.7757785467128028}
- {id: 7, label: LEG_A, length: 0.23508047097980259, volume: 0.2309780229401979, height: 0.22046035805626593}
- {id: 8, label: ARM_A, length: 0.15759794230819268, volume: 0.10603274669468524,
  height: 0.8356997971602435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
