id: syn-1588
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17536214847889015, volume: 0.09810858620220438,
  height: 0.7684294871794871}
- {id: 1, label: LEG_B, length: 0.2578281860461462, volume: 0.2654782963668526, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.06986919464472743, volume: 0.18791672336372295, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.013888111303464163, volume: 0.008572594910872228,
  height: 0.782051282051282}
- {id: 4, label: HEAD, length: 0.08482836053014452, volume: 0.11157980677643216, height: 0.8974358974358974}
- {id: 5, label: LEG_A, length: 0.21283575488652132, volume: 0.2432984079466594, height: 0.4687304565353346}
- {id: 6, label: ARM_A, length: 0.18538824411010627, volume: 0.08504558443325623,
  height: 0.8084693084693084}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
