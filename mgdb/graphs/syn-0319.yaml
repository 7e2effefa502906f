id: syn-0319
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19049153467361088, volume: 0.0972243288336114, height: 0.7955747955747954}
- {id: 1, label: LEG_B, length: 0.23801222422189222, volume: 0.26118610647656604,
  height: 0.22096908939014195}
- {id: 2, label: BODY, length: 0.06569102581020808, volume: 0.18443804034582134, height: 0.5328798185941043}
- {id: 3, label: HEAD, length: 0.08812964218487622, volume: 0.11254360685575611, height: 0.7847222222222222}
- {id: 4, label: LEG_A, length: 0.231172415114809, volume: 0.2476869406946762, height: 0.22096908939014195}
- {id: 5, label: ARM_A, length: 0.1865031579946036, volume: 0.09692097679356895, height: 0.6769073220686123}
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
