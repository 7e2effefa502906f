id: syn-3139
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16111455962079066, volume: 0.10357304387155133,
  height: 0.6158962421017625}
- {id: 1, label: LEG_B, length: 0.22326780378852817, volume: 0.2402382029247701, height: 0.353460972017673}
- {id: 2, label: BODY, length: 0.07750452758397919, volume: 0.19011005578169757, height: 0.5830469644902635}
- {id: 3, label: HEAD, length: 0.08017489351947346, volume: 0.11751846826473693, height: 0.7725894481503942}
- {id: 4, label: LEG_A, length: 0.2558076750974384, volume: 0.2474747474747475, height: 0.22913829994164556}
- {id: 5, label: ARM_A, length: 0.20213054038979014, volume: 0.1010854816824966, height: 0.8456394538868764}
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
