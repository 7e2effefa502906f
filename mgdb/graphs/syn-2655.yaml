id: syn-2655
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17904233309082118, volume: 0.10133016113334053,
  height: 0.8256259204712811}
- {id: 1, label: LEG_B, length: 0.24548619544237077, volume: 0.2532713312425651, height: 0.24749281155761274}
- {id: 2, label: BODY, length: 0.06951229302041054, volume: 0.16870336325294688, height: 0.5775486827033219}
- {id: 3, label: HEAD, length: 0.07500544879608977, volume: 0.11711906564291122, height: 0.7519708914493632}
- {id: 4, label: LEG_A, length: 0.25191139655948663, volume: 0.2591110630474749, height: 0.23519693365054184}
- {id: 5, label: ARM_A, length: 0.17904233309082115, volume: 0.10046501568076133,
  height: 0.8256259204712811}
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
