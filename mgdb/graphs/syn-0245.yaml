id: syn-0245
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.26546119846654265, volume: 0.2196078431372549,
  height: 0.9015015015015015}
- {id: 1, label: LEG_B, length: 0.2406455445708603, volume: 0.2436078431372549, height: 0.3974358974358976}
- {id: 2, label: BODY, length: 0.08316294704546459, volume: 0.19607843137254902, height: 0.6697635135135135}
- {id: 3, label: LEG_A, length: 0.2574241572237615, volume: 0.24109803921568626, height: 0.2652761457109282}
- {id: 4, label: ARM_A, length: 0.1533061526933709, volume: 0.0996078431372549, height: 0.745945945945946}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
