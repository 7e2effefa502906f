id: syn-1009
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17229025334200598, volume: 0.11521719818779426,
  height: 0.623015873015873}
- {id: 1, label: LOWBODY, length: 0.0711797747104002, volume: 0.1566136626099316,
  height: 0.5708180708180708}
- {id: 2, label: BODY, length: 0.01984865044619765, volume: 0.015723549791241007,
  height: 0.6607142857142857}
- {id: 3, label: HEAD, length: 0.09356402518351152, volume: 0.12694323532024518, height: 0.7678571428571429}
- {id: 4, label: LEG_B, length: 0.22940092921898164, volume: 0.22545971395576087,
  height: 0.34964726631393306}
- {id: 5, label: ARM_A, length: 0.1665598995370449, volume: 0.09851647863551569, height: 0.8392857142857144}
- {id: 6, label: LEG_A, length: 0.2471564675618582, volume: 0.2615261614995114, height: 0.23304473304473292}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
