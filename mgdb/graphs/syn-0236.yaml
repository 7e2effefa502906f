id: syn-0236
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2621367476934118, volume: 0.2192379762648345,
  height: 0.9015015015015015}
- {id: 1, label: LEG_B, length: 0.2377138204756823, volume: 0.24250468457214244, height: 0.3974358974358976}
- {id: 2, label: BODY, length: 0.08252138307305877, volume: 0.1951905059337914, height: 0.6697635135135135}
- {id: 3, label: LEG_A, length: 0.2542880235140781, volume: 0.24000624609618987, height: 0.2652761457109282}
- {id: 4, label: ARM_A, length: 0.16334002524376906, volume: 0.10306058713304185,
  height: 0.8277027027027027}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
