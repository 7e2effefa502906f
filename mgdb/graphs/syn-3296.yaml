id: syn-3296
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.2938601955258269, volume: 0.1949680974477958, height: 0.7452850877192981}
- {id: 1, label: BODY, length: 0.1164156763494713, volume: 0.19598317865429232, height: 0.6879385964912281}
- {id: 2, label: BODY_LEGS, length: 0.2959405542002011, volume: 0.3963167053364269,
  height: 0.27576530612244904}
- {id: 3, label: HEAD_UPARM, length: 0.2937835739245008, volume: 0.21273201856148488,
  height: 0.9466269841269843}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
