id: syn-1603
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2677485206974241, volume: 0.23887683125339118,
  height: 0.8889206712433256}
- {id: 1, label: LEG_B, length: 0.22909904159481578, volume: 0.2642430819316332, height: 0.4092854086435601}
- {id: 2, label: LOWBODY, length: 0.07389755088671464, volume: 0.1562669560499186,
  height: 0.6572199730094467}
- {id: 3, label: BODY, length: 0.01930861177154374, volume: 0.031741725447639715,
  height: 0.7587719298245614}
- {id: 4, label: LEG_A, length: 0.2395525878016963, volume: 0.2356212696690179, height: 0.25411743644826357}
- {id: 5, label: ARM_A, length: 0.17039368724780543, volume: 0.07325013564839934,
  height: 0.830079230333899}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
