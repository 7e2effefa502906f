id: syn-1288
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.30398514010775135, volume: 0.2755939155699881, height: 0.2597597597597598}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.39261854234994936, volume: 0.4606050247820886,
  height: 0.8665269042627535}
- {id: 2, label: LEG_A, length: 0.3033963175422994, volume: 0.26380105964792344, height: 0.2592592592592593}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
