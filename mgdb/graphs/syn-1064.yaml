id: syn-1064
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.027759373770554138, volume: 0.0007171671896010756,
  height: 0.9876543209876543}
- {id: 1, label: ARM_B, length: 0.18993635770633807, volume: 0.10784401613626175,
  height: 0.8322440087145971}
- {id: 2, label: LEG_B, length: 0.20550590084612108, volume: 0.2242043926490363, height: 0.4122807017543861}
- {id: 3, label: BODY, length: 0.07492754161840161, volume: 0.15768713581353652, height: 0.6181069958847738}
- {id: 4, label: LEG_A, length: 0.24928898706349426, volume: 0.27637830569251454,
  height: 0.260047281323877}
- {id: 5, label: HEAD, length: 0.08222713472560145, volume: 0.12335275661138502, height: 0.8202160493827161}
- {id: 6, label: ARM_A, length: 0.17035470426948923, volume: 0.10981622590766471,
  height: 0.768424990647213}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
