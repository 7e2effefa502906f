id: syn-2514
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_A, length: 0.23867368080782692, volume: 0.09497206703910616,
  height: 0.7606837606837605}
- {id: 1, label: BODY_LEGS, length: 0.37601592830806746, volume: 0.651668428204741,
  height: 0.3481888481888482}
- {id: 2, label: UNLABELED, length: 0.01766515718569542, volume: 0.008228899290351805,
  height: 0.7564102564102564}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.36764523369841023, volume: 0.24513060546580104,
  height: 0.8929110105580693}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
