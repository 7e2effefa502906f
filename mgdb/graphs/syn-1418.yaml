id: syn-1418
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.23497684019755607, volume: 0.25711342860821423,
  height: 0.21705426356589144}
- {id: 1, label: ARM_B, length: 0.19901217725431414, volume: 0.0996523754345307, height: 0.796969696969697}
- {id: 2, label: BODY, length: 0.08482938100978171, volume: 0.20471224410969485, height: 0.5463458110516933}
- {id: 3, label: HEAD, length: 0.08217094134747756, volume: 0.1005536243079696, height: 0.8096590909090909}
- {id: 4, label: LEG_A, length: 0.23829906272893941, volume: 0.2457834427706965, height: 0.21740662438336855}
- {id: 5, label: ARM_A, length: 0.1607115974619313, volume: 0.09218488476889404, height: 0.6284848484848484}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
