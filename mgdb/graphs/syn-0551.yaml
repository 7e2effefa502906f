id: syn-0551
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1638420573541177, volume: 0.09485213581599124, height: 0.6771874999999999}
- {id: 1, label: HEAD, length: 0.09117236308373339, volume: 0.12475355969331875, height: 0.8890624999999999}
- {id: 2, label: BODY, length: 0.08587551682072612, volume: 0.1951807228915663, height: 0.6337425595238094}
- {id: 3, label: LEG_B, length: 0.24891528402757085, volume: 0.26407447973713033,
  height: 0.2575383771929824}
- {id: 4, label: ARM_A, length: 0.1656023779351678, volume: 0.10865279299014241, height: 0.6534375}
- {id: 5, label: LEG_A, length: 0.24459240077868408, volume: 0.21248630887185105,
  height: 0.2516927083333333}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
