id: syn-0294
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24311430693543312, volume: 0.09700385642242657,
  height: 0.772367294520548}
- {id: 1, label: BODY_LEGS, length: 0.41139367886195016, volume: 0.6954909522396914,
  height: 0.35869077026723556}
- {id: 2, label: HEAD, length: 0.11098575493519662, volume: 0.11287451794719668, height: 0.8966181506849316}
- {id: 3, label: ARM_A, length: 0.23450625926742008, volume: 0.09463067339068525,
  height: 0.6881024860476916}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
