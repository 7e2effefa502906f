id: syn-2869
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2669313601769039, volume: 0.21801454856653832,
  height: 0.7689314194577354}
- {id: 1, label: LOWBODY, length: 0.07352273934621109, volume: 0.18121523320496363,
  height: 0.5942982456140351}
- {id: 2, label: BODY, length: 0.013094918111478605, volume: 0.010162601626016262,
  height: 0.6865497076023391}
- {id: 3, label: LEG_B, length: 0.2291987082466674, volume: 0.25032092426187424, height: 0.35295055821371607}
- {id: 4, label: ARM_A, length: 0.15971248928047402, volume: 0.084403080872914, height: 0.8525105868118573}
- {id: 5, label: LEG_A, length: 0.25753978483826495, volume: 0.2558836114676937, height: 0.23866146848602984}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
