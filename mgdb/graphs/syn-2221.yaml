id: syn-2221
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2771565186280385, volume: 0.1066869300911854, height: 0.8263910969793323}
- {id: 1, label: BODY_LEGS, length: 0.3879011903222858, volume: 0.6578267477203646,
  height: 0.31970121381886096}
- {id: 2, label: HEAD, length: 0.12161496082471286, volume: 0.12712765957446806, height: 0.8052287581699347}
- {id: 3, label: ARM_A, length: 0.21332733022496297, volume: 0.10835866261398175,
  height: 0.6766884531590414}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
