id: syn-0751
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18568975058491946, volume: 0.1169223877253892, height: 0.6645378151260506}
- {id: 1, label: BODY, length: 0.07882442905791909, volume: 0.1946466569604659, height: 0.5823529411764706}
- {id: 2, label: UNLABELED, length: 0.011825655032988196, volume: 0.0075036398252883866,
  height: 0.6823529411764706}
- {id: 3, label: HEAD, length: 0.08289961461915364, volume: 0.1165864038526151, height: 0.7764705882352941}
- {id: 4, label: LEG_B, length: 0.24278906411409087, volume: 0.24022846903348638,
  height: 0.23704630788485595}
- {id: 5, label: ARM_A, length: 0.15171876830964845, volume: 0.0864598499272035, height: 0.8470588235294118}
- {id: 6, label: LEG_A, length: 0.24625271828128034, volume: 0.23765259267555155,
  height: 0.23679599499374207}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
