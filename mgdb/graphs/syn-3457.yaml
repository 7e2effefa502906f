id: syn-3457
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1918962930305247, volume: 0.11230112053488515, height: 0.6139705882352942}
- {id: 1, label: BODY, length: 0.0654540778473014, volume: 0.14275985884974926, height: 0.5783730158730158}
- {id: 2, label: HEAD, length: 0.09946070433229343, volume: 0.12957345384758248, height: 0.7598684210526315}
- {id: 3, label: ARM_A, length: 0.19293937176683254, volume: 0.11459171670897045,
  height: 0.8469328703703702}
- {id: 4, label: LEG_B, length: 0.2475877599381076, volume: 0.26570915619389585, height: 0.23564369658119655}
- {id: 5, label: LEG_A, length: 0.20266179308494037, volume: 0.2350646938649167, height: 0.39566798941798936}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
