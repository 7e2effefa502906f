id: syn-1257
topology: ARM*2+BODY_LEGS+HEAD+HEAD_UPARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.22260732750439186, volume: 0.10859094491636746,
  height: 0.7324324324324324}
- {id: 1, label: HEAD_UPARM, length: 0.12185696960229193, volume: 0.06629302040458884,
  height: 0.97724039829303}
- {id: 2, label: BODY_LEGS, length: 0.34567374713244753, volume: 0.6590769769682109,
  height: 0.3720876048462255}
- {id: 3, label: HEAD, length: 0.0897541739518333, volume: 0.0631403800683072, height: 0.8706563706563708}
- {id: 4, label: HEAD, length: 0.10308087224143259, volume: 0.018653121989666344,
  height: 0.9333333333333335}
- {id: 5, label: ARM_A, length: 0.1170269095676027, volume: 0.08424555565285927, height: 0.836036036036036}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
