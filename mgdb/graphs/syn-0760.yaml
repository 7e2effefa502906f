id: syn-0760
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17555141242107392, volume: 0.10433115271824948,
  height: 0.7211640211640213}
- {id: 1, label: HEAD, length: 0.07528037049069915, volume: 0.11245206406496729, height: 0.7735042735042735}
- {id: 2, label: LOWBODY, length: 0.08774973340361089, volume: 0.21351229415745543,
  height: 0.5657242063492063}
- {id: 3, label: BODY, length: 0.01815335997049656, volume: 0.018384840965486125,
  height: 0.6785714285714285}
- {id: 4, label: LEG_B, length: 0.23943966590043794, volume: 0.22309948116399725,
  height: 0.2380952380952381}
- {id: 5, label: ARM_A, length: 0.1571629880843751, volume: 0.08177306564403339, height: 0.8510378510378512}
- {id: 6, label: LEG_A, length: 0.2466624697293065, volume: 0.24644710128581093, height: 0.22910052910052905}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
