id: syn-3571
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17329281857760917, volume: 0.11263082778306374,
  height: 0.7372427983539095}
- {id: 1, label: LEG_B, length: 0.23574354334326972, volume: 0.23667935299714557,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.07516081645696132, volume: 0.1768553758325404, height: 0.6493055555555556}
- {id: 3, label: HEAD, length: 0.10016593246399311, volume: 0.12833016175071357, height: 0.8879142300194933}
- {id: 4, label: LEG_A, length: 0.2539702161601246, volume: 0.23656041864890578, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.16166667299804208, volume: 0.10894386298763081,
  height: 0.6915708812260536}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
