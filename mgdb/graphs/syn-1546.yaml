id: syn-1546
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23316777674046293, volume: 0.09330783938814531,
  height: 0.6770569046756068}
- {id: 1, label: BODY_LEGS, length: 0.4315863397719912, volume: 0.7153601019757807,
  height: 0.32209737827715346}
- {id: 2, label: HEAD, length: 0.09180520347909556, volume: 0.10044614404079032, height: 0.7800963081861958}
- {id: 3, label: ARM_A, length: 0.24344068000845043, volume: 0.09088591459528361,
  height: 0.8300561797752809}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
