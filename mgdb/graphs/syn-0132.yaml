id: syn-0132
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1611904434994788, volume: 0.0942268365581249, height: 0.636904761904762}
- {id: 1, label: LEG_B, length: 0.24162267444719862, volume: 0.21912851974201664,
  height: 0.22648083623693377}
- {id: 2, label: BODY, length: 0.09986269036214772, volume: 0.23391536888469402, height: 0.566137566137566}
- {id: 3, label: LEG_A, length: 0.25315746058757654, volume: 0.24933144565046403,
  height: 0.22256728778467896}
- {id: 4, label: HEAD, length: 0.07368638127514138, volume: 0.1053956268680195, height: 0.7730158730158732}
- {id: 5, label: ARM_A, length: 0.17048034982845703, volume: 0.09800220229668082,
  height: 0.8285714285714284}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
