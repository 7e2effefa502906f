id: syn-0976
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16737402888638309, volume: 0.1323349881989094, height: 0.5667641325536061}
- {id: 1, label: LEG_B, length: 0.15904153988368508, volume: 0.08309595507446894,
  height: 0.1630409356725146}
- {id: 2, label: LEG_A, length: 0.0810263784138999, volume: 0.1715634410352405, height: 0.4157363104731526}
- {id: 3, label: BODY, length: 0.053632092142686535, volume: 0.09188573288841866,
  height: 0.5883040935672514}
- {id: 4, label: HEAD_UPARM, length: 0.10633730475894378, volume: 0.15398388540734106,
  height: 0.8499025341130605}
- {id: 5, label: LEG_A, length: 0.24163749530974596, volume: 0.2579148693741352, height: 0.24577208787735108}
- {id: 6, label: ARM_A, length: 0.19095116060465575, volume: 0.10922112802148612,
  height: 0.6040100250626564}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
