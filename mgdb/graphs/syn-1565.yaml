id: syn-1565
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.2658967850904355, volume: 0.2612201021230852, height: 0.26018099547511314}
- {id: 1, label: ARM_B, length: 0.1880478306460715, volume: 0.10037624294544478, height: 0.7690365190365189}
- {id: 2, label: BODY, length: 0.07868666069710802, volume: 0.19363074442354208, height: 0.6798642533936651}
- {id: 3, label: LEG_A, length: 0.21949633918803993, volume: 0.2403923676431067, height: 0.4687304565353346}
- {id: 4, label: HEAD, length: 0.08679602370228967, volume: 0.11058855146466005, height: 0.8970588235294117}
- {id: 5, label: ARM_A, length: 0.1610763606760554, volume: 0.09379199140016126, height: 0.7007783882783883}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
