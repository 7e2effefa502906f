id: syn-2659
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23684199575042536, volume: 0.09071428571428572,
  height: 0.827982326951399}
- {id: 1, label: BODY_LEGS, length: 0.418204343869512, volume: 0.7138775510204082,
  height: 0.31620029455080995}
- {id: 2, label: HEAD, length: 0.10811166462963732, volume: 0.10622448979591838, height: 0.7725894481503942}
- {id: 3, label: ARM_A, length: 0.23684199575042536, volume: 0.08918367346938776,
  height: 0.827982326951399}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
