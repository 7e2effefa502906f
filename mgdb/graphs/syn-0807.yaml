id: syn-0807
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2695111515529938, volume: 0.2578953002890483, height: 0.243879472693032}
- {id: 1, label: BODY_ARM, length: 0.0946079922468471, volume: 0.18081575848410233,
  height: 0.5686037126715092}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.35901484018500673, volume: 0.3000749384434214,
  height: 0.8578973225251783}
- {id: 3, label: LEG_A, length: 0.2768660160151524, volume: 0.2612140027834279, height: 0.25423728813559326}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
