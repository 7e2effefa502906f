id: syn-3044
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1763376575635307, volume: 0.10463796625557993, height: 0.635204081632653}
- {id: 1, label: LEG_B, length: 0.21699096984594912, volume: 0.23969130665052582,
  height: 0.34985422740524774}
- {id: 2, label: BODY, length: 0.07660738006218845, volume: 0.18657789210864795, height: 0.5765306122448979}
- {id: 3, label: UNLABELED, length: 0.011175380511996583, volume: 0.003253385791026708,
  height: 0.6734693877551021}
- {id: 4, label: HEAD, length: 0.07920267273024961, volume: 0.11674358780358629, height: 0.7653061224489796}
- {id: 5, label: LEG_A, length: 0.2489968241353161, volume: 0.24861920254218053, height: 0.22680015402387366}
- {id: 6, label: ARM_A, length: 0.19068911515076956, volume: 0.10047665884845274,
  height: 0.846111417539989}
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
