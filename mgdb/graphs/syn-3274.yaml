id: syn-3274
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.24063455603866693, volume: 0.10241231315672636,
  height: 0.7398989898989898}
- {id: 1, label: BODY_LEGS, length: 0.39522195872399235, volume: 0.6764096492526269,
  height: 0.3697583511016347}
- {id: 2, label: HEAD_UPARM, length: 0.3641434852373407, volume: 0.22117803759064672,
  height: 0.9007187780772687}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
