id: syn-3033
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19403343290203665, volume: 0.10491828553808202,
  height: 0.8456394538868764}
- {id: 1, label: LEG_B, length: 0.2501733796529841, volume: 0.26626580326857846, height: 0.23444062619320344}
- {id: 2, label: BODY, length: 0.07126667474984194, volume: 0.1704440333024977, height: 0.5882352941176472}
- {id: 3, label: HEAD, length: 0.07717559513295151, volume: 0.1187172371261178, height: 0.7725894481503942}
- {id: 4, label: LEG_A, length: 0.21331748466014916, volume: 0.23635522664199815,
  height: 0.40026893769610034}
- {id: 5, label: ARM_A, length: 0.19403343290203662, volume: 0.10329941412272588,
  height: 0.8456394538868764}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
