id: syn-1893
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1784289972751621, volume: 0.11743866796563633, height: 0.5884074941451992}
- {id: 1, label: LEG_B, length: 0.1534969574452368, volume: 0.08015233371711983, height: 0.1693989071038251}
- {id: 2, label: LEG_A, length: 0.08972818851960283, volume: 0.1702240722699495, height: 0.40671350507416076}
- {id: 3, label: HEAD, length: 0.09230368694584555, volume: 0.11974138694535469, height: 0.8678881388621025}
- {id: 4, label: BODY, length: 0.0698616711250356, volume: 0.16092463023647152, height: 0.5987509758001561}
- {id: 5, label: LEG_A, length: 0.24221625531628843, volume: 0.25037640598706934,
  height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.17396424337282868, volume: 0.10114250287839872,
  height: 0.7931533269045324}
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
