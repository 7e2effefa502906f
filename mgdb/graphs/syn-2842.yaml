id: syn-2842
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2537232732761312, volume: 0.21440841743611772, height: 0.46658816602884884}
- {id: 1, label: BODY_ARM, length: 0.08644088955641607, volume: 0.19422374919476057,
  height: 0.7031344183242917}
- {id: 2, label: LEG_A, length: 0.3304081111872699, volume: 0.3149022976164913, height: 0.2979204339963834}
- {id: 3, label: HEAD_UPARM, length: 0.1001660778452389, volume: 0.18058836160618424,
  height: 0.8984859766691486}
- {id: 4, label: ARM_A, length: 0.2292616481349439, volume: 0.09587717414644621, height: 0.8612869198312236}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
