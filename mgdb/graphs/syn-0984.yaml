id: syn-0984
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15286765172438127, volume: 0.09869401349811552,
  height: 0.8326984126984127}
- {id: 1, label: LEG_B, length: 0.20525172722412038, volume: 0.22228065562275395,
  height: 0.2785714285714286}
- {id: 2, label: BODY, length: 0.07807692154024856, volume: 0.036725392234201064,
  height: 0.7336309523809524}
- {id: 3, label: LOWBODY, length: 0.06886791305473962, volume: 0.1724077482689105,
  height: 0.6587301587301588}
- {id: 4, label: HEAD, length: 0.1299790270420029, volume: 0.1404154614777807, height: 0.9246913580246913}
- {id: 5, label: LEG_A, length: 0.2091635161347151, volume: 0.23279866771846786, height: 0.26564625850340134}
- {id: 6, label: ARM_A, length: 0.15579324327979213, volume: 0.09667806117977036,
  height: 0.8331746031746032}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
