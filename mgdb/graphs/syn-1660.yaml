id: syn-1660
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2329251335381095, volume: 0.1954206602768903, height: 0.2381436314363144}
- {id: 1, label: ARM_A, length: 0.191154222822129, volume: 0.15242279020234292, height: 0.6772875816993463}
- {id: 2, label: BODY, length: 0.07789758461865852, volume: 0.19129392971246006, height: 0.6241830065359476}
- {id: 3, label: UNLABELED, length: 0.012953346761630978, volume: 0.005857294994675186,
  height: 0.7500000000000001}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.2542185109595759, volume: 0.21206070287539935,
  height: 0.8810763888888888}
- {id: 5, label: LEG_A, length: 0.23085120129989603, volume: 0.24294462193823216,
  height: 0.28156565656565663}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
