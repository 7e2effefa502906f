id: syn-0686
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18752423618424244, volume: 0.10960742646236439,
  height: 0.835496957403651}
- {id: 1, label: LEG_B, length: 0.2804215864831776, volume: 0.26261044625880775, height: 0.23186274509803928}
- {id: 2, label: BODY, length: 0.07357485841323472, volume: 0.17134548708198188, height: 0.5836134453781513}
- {id: 3, label: LEG_A, length: 0.23048258537367103, volume: 0.24080080527905157,
  height: 0.3897058823529412}
- {id: 4, label: HEAD, length: 0.08355817011533075, volume: 0.11833128285426686, height: 0.7752941176470589}
- {id: 5, label: ARM_A, length: 0.14443856343034364, volume: 0.09730455206352757,
  height: 0.6069053708439899}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
