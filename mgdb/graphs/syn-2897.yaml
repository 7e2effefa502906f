id: syn-2897
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.24563830751151397, volume: 0.2510433386837881, height: 0.28579527048914805}
- {id: 1, label: ARM_A, length: 0.15364657497869813, volume: 0.10476190476190476,
  height: 0.7444581280788177}
- {id: 2, label: BODY, length: 0.07771154536611458, volume: 0.18073836276083463, height: 0.6784547152194211}
- {id: 3, label: HEAD_UPARM, length: 0.27093608222951815, volume: 0.2071696094168004,
  height: 0.8983516483516482}
- {id: 4, label: LEG_A, length: 0.2520674899141551, volume: 0.256286784376672, height: 0.271596459096459}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
