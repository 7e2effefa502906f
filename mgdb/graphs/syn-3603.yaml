id: syn-3603
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02599152207557855, volume: 0.002505817075353499,
  height: 0.5662650602409639}
- {id: 1, label: ARM_B, length: 0.13122925707265537, volume: 0.10619891414593402,
  height: 0.7014143530644316}
- {id: 2, label: UNLABELED, length: 0.015813459459768708, volume: 0.0005369608018614642,
  height: 0.5903614457831325}
- {id: 3, label: LEG_B, length: 0.2278729594857428, volume: 0.21621621621621623, height: 0.38925702811244983}
- {id: 4, label: BODY, length: 0.07936680786388971, volume: 0.15816478730386016, height: 0.668925702811245}
- {id: 5, label: LEG_A, length: 0.2578856732236201, volume: 0.26901736173259355, height: 0.2723200494284831}
- {id: 6, label: HEAD, length: 0.09143175914173045, volume: 0.13740230296521688, height: 0.8909321496512366}
- {id: 7, label: ARM_A, length: 0.17040856167701424, volume: 0.10995763975896426,
  height: 0.7654618473895582}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
