id: syn-3599
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2508888886933453, volume: 0.1082004555808656, height: 0.7841956059532246}
- {id: 1, label: BODY_LEGS, length: 0.4163137156006851, volume: 0.6447668145306318,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.12079712755230008, volume: 0.13853255005395038, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.2120002681536696, volume: 0.10850017983455221, height: 0.6763606148732861}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
