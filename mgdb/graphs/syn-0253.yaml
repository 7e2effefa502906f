id: syn-0253
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1922926420353365, volume: 0.09900542495479205, height: 0.48520960108181216}
- {id: 1, label: LEG_B, length: 0.13580588748226902, volume: 0.07037371910789632,
  height: 0.12169650468883206}
- {id: 2, label: LEG_A, length: 0.09570606939578051, volume: 0.18505123568414705,
  height: 0.33169934640522875}
- {id: 3, label: HEAD, length: 0.077025521737611, volume: 0.107293550331525, height: 0.7410714285714287}
- {id: 4, label: BODY, length: 0.0769608253231247, volume: 0.19183242917420132, height: 0.501470588235294}
- {id: 5, label: LEG_A, length: 0.22542998829811256, volume: 0.24502712477396021,
  height: 0.20472136222910212}
- {id: 6, label: ARM_A, length: 0.19677906572776568, volume: 0.10141651597347799,
  height: 0.8094919786096257}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
