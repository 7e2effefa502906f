id: syn-2791
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.22300577399161595, volume: 0.09227137432002464,
  height: 0.7829499817451626}
- {id: 1, label: HEAD, length: 0.10097534911176155, volume: 0.10356153135584521, height: 0.9085090361445785}
- {id: 2, label: BODY_LEGS, length: 0.4294680475582251, volume: 0.7228779636662219,
  height: 0.3696213425129088}
- {id: 3, label: ARM_A, length: 0.24655082933839748, volume: 0.08128913065790824,
  height: 0.8429101019462463}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
