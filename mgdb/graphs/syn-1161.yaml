id: syn-1161
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16003845790390966, volume: 0.10963802878325339,
  height: 0.6786133960047004}
- {id: 1, label: LEG_B, length: 0.22242215257754094, volume: 0.21360662887047535,
  height: 0.40965250965250966}
- {id: 2, label: BODY, length: 0.06954953144812052, volume: 0.1411251635412124, height: 0.6565315315315317}
- {id: 3, label: HEAD, length: 0.10789177526991174, volume: 0.1515045791539468, height: 0.8776671408250354}
- {id: 4, label: LEG_A, length: 0.25781211069982013, volume: 0.2671609245529874, height: 0.27849588719153934}
- {id: 5, label: ARM_A, length: 0.1822859721006969, volume: 0.11696467509812473, height: 0.7620656370656369}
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
