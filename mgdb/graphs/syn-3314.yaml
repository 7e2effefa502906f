id: syn-3314
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02235052421999683, volume: 0.0006692218774715581,
  height: 0.7208333333333334}
- {id: 1, label: ARM_B, length: 0.1865249784868447, volume: 0.12380604733223827, height: 0.815297619047619}
- {id: 2, label: HEAD, length: 0.08062731143273431, volume: 0.12703048001460124, height: 0.8996323529411764}
- {id: 3, label: BODY, length: 0.08508656384820298, volume: 0.17156415404270856, height: 0.6878676470588238}
- {id: 4, label: ARM_A, length: 0.15360648086281195, volume: 0.09241345744357243,
  height: 0.8155241935483871}
- {id: 5, label: LEG_B, length: 0.23382059500491542, volume: 0.24122406765224802,
  height: 0.29399999999999993}
- {id: 6, label: LEG_A, length: 0.23798354614449377, volume: 0.24329257163716012,
  height: 0.28774509803921566}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
