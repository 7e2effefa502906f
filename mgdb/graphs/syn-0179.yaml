id: syn-0179
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.28478738738279086, volume: 0.09401206414594675,
  height: 0.7442922374429224}
- {id: 1, label: BODY_LEGS, length: 0.5711030073305495, volume: 0.7584228336030602,
  height: 0.37203739943465963}
- {id: 2, label: HEAD_UPARM, length: 0.14410960528665948, volume: 0.1475651022509931,
  height: 0.8972602739726028}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
