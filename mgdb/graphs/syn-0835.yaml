id: syn-0835
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.28240036594193707, volume: 0.19063473311137363,
  height: 0.7544011544011544}
- {id: 1, label: BODY, length: 0.1050167995470117, volume: 0.1871979379228869, height: 0.6934523809523809}
- {id: 2, label: BODY_LEGS, length: 0.30360985209285507, volume: 0.40468263344431316,
  height: 0.27954545454545454}
- {id: 3, label: HEAD_UPARM, length: 0.30897298241819615, volume: 0.21748469552142627,
  height: 0.9604308390022677}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
