id: syn-3981
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4200
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1884211493215021, volume: 0.4693877551020407,
  height: 0.5705128205128205}
- {id: 1, label: LEG_A, length: 0.17516071368542774, volume: 0.10590903027877817,
  height: 0.1581196581196581}
- {id: 2, label: ARM_A, length: 0.15911628140029163, volume: 0.07896491930105375,
  height: 0.8651282051282052}
- {id: 3, label: ARM_B, length: 0.1841572094610206, volume: 0.10217420301453914, height: 0.8651635720601238}
- {id: 4, label: LEG_B, length: 0.18314029439001203, volume: 0.11044417767106843,
  height: 0.1530920060331825}
- {id: 5, label: BODY, length: 0.021010181429644198, volume: 0.023876217153528077,
  height: 0.8012820512820512}
- {id: 6, label: HEAD, length: 0.08899417031210177, volume: 0.1092436974789916, height: 0.9102564102564101}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [5, 6]
