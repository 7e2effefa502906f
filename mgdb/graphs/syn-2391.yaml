id: syn-2391
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1391015905956036, volume: 0.11241079967630396, height: 0.7069597069597069}
- {id: 1, label: LEG_B, length: 0.2598892697597099, volume: 0.23887294931214595, height: 0.39935897435897433}
- {id: 2, label: BODY, length: 0.08022925126756847, volume: 0.13367174280879862, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09944919509872997, volume: 0.157875377032296, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.26473588931896636, volume: 0.25020231001250637,
  height: 0.2764423076923077}
- {id: 5, label: ARM_A, length: 0.15659480395942182, volume: 0.10696682115794892,
  height: 0.6821581196581197}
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
