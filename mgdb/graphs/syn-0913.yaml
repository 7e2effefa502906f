id: syn-0913
topology: ARM_C+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.17726863537032672, volume: 0.12231648199445981,
  height: 0.7208132045088568}
- {id: 1, label: LEG_B, length: 0.28874261821349934, volume: 0.23493767313019387,
  height: 0.27188552188552184}
- {id: 2, label: BODY, length: 0.03182531855583096, volume: 0.046052631578947366,
  height: 0.611111111111111}
- {id: 3, label: LOWARM_A, length: 0.03590108312369315, volume: 0.04951523545706371,
  height: 0.6867283950617284}
- {id: 4, label: HEAD_UPARM, length: 0.16058400915872556, volume: 0.308691135734072,
  height: 0.85}
- {id: 5, label: LEG_A, length: 0.3056783355779242, volume: 0.23848684210526314, height: 0.27251683501683494}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
