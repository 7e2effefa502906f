id: syn-2431
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: UNLABELED, length: 0.036180234104304786, volume: 0.0018636434228917534,
  height: 0.6824324324324325}
- {id: 1, label: ARM_B, length: 0.17431917017153398, volume: 0.11686597297717037,
  height: 0.7994087837837838}
- {id: 2, label: UNLABELED, length: 0.01863356670368917, volume: 0.0005435626650100947,
  height: 0.6807432432432431}
- {id: 3, label: BODY_LEGS, length: 0.24247756546313035, volume: 0.3257493399596211,
  height: 0.31160572337042924}
- {id: 4, label: BODY, length: 0.05089072822312345, volume: 0.10319925454263085, height: 0.7114864864864865}
- {id: 5, label: HEAD, length: 0.07996448641583506, volume: 0.1305326914117099, height: 0.9040540540540539}
- {id: 6, label: LEG_A, length: 0.1914250417231871, volume: 0.22293834446342597, height: 0.4939544807965861}
- {id: 7, label: ARM_A, length: 0.15030731501611722, volume: 0.094346948283895, height: 0.8646235521235524}
- {id: 8, label: UNLABELED, length: 0.02384458266775793, volume: 0.0012424289485945023,
  height: 0.8648648648648649}
- {id: 9, label: UNLABELED, length: 0.031957309511320905, volume: 0.0027178133250504734,
  height: 0.859073359073359}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
