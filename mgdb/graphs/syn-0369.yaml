id: syn-0369
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.22744133345685374, volume: 0.09155766944114149,
  height: 0.7480694980694981}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.34807094904822156, volume: 0.20689655172413793,
  height: 0.8995700245700246}
- {id: 2, label: BODY_LEGS, length: 0.4244877174949246, volume: 0.7015457788347206,
  height: 0.3605056669572798}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
