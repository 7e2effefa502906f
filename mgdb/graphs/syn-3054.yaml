id: syn-3054
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.22124108678102003, volume: 0.21667035153659073,
  height: 0.4075301204819277}
- {id: 1, label: ARM_B, length: 0.1735996431071504, volume: 0.10383963446090352, height: 0.703070345899728}
- {id: 2, label: BODY, length: 0.08844854581456323, volume: 0.20333112241137888, height: 0.681392235609103}
- {id: 3, label: LEG_A, length: 0.26857519739059993, volume: 0.2590463556636451, height: 0.2733154841588576}
- {id: 4, label: HEAD, length: 0.08244968517780878, volume: 0.11961087773601592, height: 0.9029057406094968}
- {id: 5, label: ARM_A, length: 0.1656858417288576, volume: 0.09750165819146583, height: 0.7197823552273611}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
