id: syn-0862
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.06734112239580095, volume: 0.16526416240131864, height: 0.6643835616438356}
- {id: 1, label: LEG_B, length: 0.2573709740469163, volume: 0.25132298082762206, height: 0.28144458281444573}
- {id: 2, label: ARM_B, length: 0.16397504091033246, volume: 0.1062722304155461, height: 0.7665964172813489}
- {id: 3, label: LEG_A, length: 0.25910962875582727, volume: 0.24047887568317863,
  height: 0.28830837846447904}
- {id: 4, label: UNLABELED, length: 0.016378738745228143, volume: 0.009542812527110263,
  height: 0.7671232876712328}
- {id: 5, label: HEAD, length: 0.08544244119296025, volume: 0.12544460831092216, height: 0.8904109589041096}
- {id: 6, label: ARM_A, length: 0.1503820539529346, volume: 0.10167432983430208, height: 0.706372840976772}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
