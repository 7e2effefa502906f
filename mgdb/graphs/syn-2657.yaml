id: syn-2657
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1800071096591107, volume: 0.09337097448766205, height: 0.7980437284234752}
- {id: 1, label: LEG_B, length: 0.2391046411405139, volume: 0.2672521957340025, height: 0.19895432030820032}
- {id: 2, label: BODY, length: 0.07178907524866444, volume: 0.17524048515265575, height: 0.48852848101265817}
- {id: 3, label: HEAD, length: 0.07573597045871244, volume: 0.10895023002927644, height: 0.714003164556962}
- {id: 4, label: LEG_A, length: 0.24817421005753337, volume: 0.25397323295692176,
  height: 0.1986791414419372}
- {id: 5, label: ARM_A, length: 0.18518899343546505, volume: 0.10121288163948136,
  height: 0.7924422933730453}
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
