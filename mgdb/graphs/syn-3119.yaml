id: syn-3119
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23667000720232115, volume: 0.10365716849899037,
  height: 0.8221544715447155}
- {id: 1, label: BODY_LEGS, length: 0.3953853082407408, volume: 0.6690599057662104,
  height: 0.37250554323725055}
- {id: 2, label: UNLABELED, length: 0.017191761430024686, volume: 0.004038590980480144,
  height: 0.7804878048780488}
- {id: 3, label: HEAD, length: 0.11047118447570382, volume: 0.12093336324882208, height: 0.8963414634146342}
- {id: 4, label: ARM_A, length: 0.24028173865120944, volume: 0.10231097150549699,
  height: 0.8459563543003852}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
