id: syn-2276
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1028436948232079, volume: 0.09944874851013111, height: 0.71875}
- {id: 1, label: LEG_B, length: 0.2937298443158855, volume: 0.2294398092967819, height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.09914742624695158, volume: 0.12455303933253874, height: 0.6587719298245613}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10557406582356174, volume: 0.20969904648390944,
  height: 0.8874269005847951}
- {id: 4, label: LEG_A, length: 0.2958612739671854, volume: 0.2349523241954708, height: 0.2673572228443448}
- {id: 5, label: ARM_A, length: 0.1028436948232079, volume: 0.10190703218116806, height: 0.71875}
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
