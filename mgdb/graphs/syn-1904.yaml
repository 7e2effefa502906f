id: syn-1904
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02202640743906478, volume: 0.0013452483905063899,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.016714057459950197, volume: 0.0007687133660036514,
  height: 0.9675324675324675}
- {id: 2, label: ARM_B, length: 0.15588905930779748, volume: 0.08945901796867493,
  height: 0.8935064935064934}
- {id: 3, label: LEG_B, length: 0.23722349939755097, volume: 0.2528106082444509, height: 0.26785714285714285}
- {id: 4, label: HEAD, length: 0.07763112198716104, volume: 0.11098299221677718, height: 0.9017857142857142}
- {id: 5, label: BODY, length: 0.0779414357520508, volume: 0.20140290189295665, height: 0.6760886172650878}
- {id: 6, label: ARM_A, length: 0.1723999402161456, volume: 0.09935620255597195, height: 0.7377461248428989}
- {id: 7, label: LEG_A, length: 0.24017447844027914, volume: 0.2438743153646584, height: 0.26785714285714285}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
