id: syn-2059
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2877889889557438, volume: 0.2651012891344383, height: 0.24327956989247315}
- {id: 1, label: BODY_ARM, length: 0.08506297579652886, volume: 0.1929097605893186,
  height: 0.596057347670251}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.34003126075684653, volume: 0.2818600368324125,
  height: 0.8642473118279569}
- {id: 3, label: LEG_A, length: 0.28711677449088074, volume: 0.26012891344383055,
  height: 0.24283154121863804}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
