id: syn-3042
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1762124531979188, volume: 0.10483870967741934, height: 0.6314162028447743}
- {id: 1, label: LEG_B, length: 0.2533787815107384, volume: 0.26574500768049153, height: 0.2320483749055177}
- {id: 2, label: BODY, length: 0.07378275688739917, volume: 0.16989247311827954, height: 0.5816326530612245}
- {id: 3, label: UNLABELED, length: 0.011155825399577698, volume: 0.003302611367127496,
  height: 0.6734693877551021}
- {id: 4, label: HEAD, length: 0.07906408083465795, volume: 0.1185099846390169, height: 0.7653061224489796}
- {id: 5, label: LEG_A, length: 0.21605066219714197, volume: 0.2356374807987711, height: 0.396184560780834}
- {id: 6, label: ARM_A, length: 0.1903554399725662, volume: 0.102073732718894, height: 0.846111417539989}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
