id: syn-4393
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1410
nodes:
- {id: 0, label: LEG_A, length: 0.21089211049413398, volume: 0.1540824161760942, height: 0.21992110453648905}
- {id: 1, label: BODY_LEGS, length: 0.13663952170426136, volume: 0.37125671871000765,
  height: 0.6285216840772395}
- {id: 2, label: LEG_B, length: 0.21894669596952748, volume: 0.1501151778858459, height: 0.2137820512820513}
- {id: 3, label: ARM_A, length: 0.17023233994353018, volume: 0.1030202201177374, height: 0.7306166056166056}
- {id: 4, label: BODY, length: 0.021437573337672964, volume: 0.02764269260302022,
  height: 0.8258547008547008}
- {id: 5, label: HEAD, length: 0.06618626389805204, volume: 0.1019964166879959, height: 0.9230769230769229}
- {id: 6, label: ARM_B, length: 0.17566549465282202, volume: 0.09188635781929869,
  height: 0.7161803713527854}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
