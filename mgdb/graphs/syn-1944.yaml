id: syn-1944
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16755700680968313, volume: 0.10909773730166179,
  height: 0.7530864197530863}
- {id: 1, label: LEG_B, length: 0.2691020573413563, volume: 0.23537695990986757, height: 0.25730496453900703}
- {id: 2, label: BODY, length: 0.08142692030512609, volume: 0.19885456764623038, height: 0.6674509803921568}
- {id: 3, label: HEAD, length: 0.08061621800367567, volume: 0.117078208618909, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.22654982831079867, volume: 0.2443901981034644, height: 0.3}
- {id: 5, label: ARM_A, length: 0.17474796922935995, volume: 0.09520232841986666,
  height: 0.6726881720430106}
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
