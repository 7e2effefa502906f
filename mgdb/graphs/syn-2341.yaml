id: syn-2341
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16760760410748213, volume: 0.10240107711870745,
  height: 0.593103448275862}
- {id: 1, label: LEG_B, length: 0.24550467337780837, volume: 0.2405565113321864, height: 0.3498236331569665}
- {id: 2, label: BODY, length: 0.08054202900668536, volume: 0.18827137407435113, height: 0.5835648148148147}
- {id: 3, label: HEAD, length: 0.08970583556767171, volume: 0.1251402498317002, height: 0.777124183006536}
- {id: 4, label: ARM_A, length: 0.18189685782367876, volume: 0.10636547236143316,
  height: 0.8336917562724013}
- {id: 5, label: LEG_A, length: 0.2347430001166736, volume: 0.23726531528162165, height: 0.23412135539795106}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
