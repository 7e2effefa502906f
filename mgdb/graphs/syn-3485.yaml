id: syn-3485
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.19468164625438236, volume: 0.11459506821880086,
  height: 0.7503115911923557}
- {id: 1, label: LOWARM_A, length: 0.09082037581775364, volume: 0.16917010889973713,
  height: 0.680722891566265}
- {id: 2, label: HEAD_UPARM, length: 0.12016975967574484, volume: 0.20227813243209414,
  height: 0.8855421686746987}
- {id: 3, label: LEG_B, length: 0.3299394377425708, volume: 0.2812617348854675, height: 0.2784723800863832}
- {id: 4, label: LEG_A, length: 0.2643887805095484, volume: 0.23269495556390038, height: 0.4578313253012048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
