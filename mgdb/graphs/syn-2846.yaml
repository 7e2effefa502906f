id: syn-2846
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21833086653119368, volume: 0.08610567514677103,
  height: 0.8032220943613346}
- {id: 1, label: BODY, length: 0.017786497463026116, volume: 0.010196724688433412,
  height: 0.8087201125175809}
- {id: 2, label: HEAD, length: 0.09555567514952158, volume: 0.1060871356473375, height: 0.9113924050632911}
- {id: 3, label: BODY_LEGS, length: 0.4372978509790618, volume: 0.7098568338654856,
  height: 0.369292776623213}
- {id: 4, label: ARM_A, length: 0.2310291098771968, volume: 0.08775363065197239, height: 0.8598907917597417}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
