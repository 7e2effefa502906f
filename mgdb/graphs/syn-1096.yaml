id: syn-1096
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23368737530842423, volume: 0.10640934844192636,
  height: 0.6952205882352941}
- {id: 1, label: BODY_LEGS, length: 0.363316799734158, volume: 0.6469546742209632,
  height: 0.3178534571723426}
- {id: 2, label: UNLABELED, length: 0.018748239321991076, volume: 0.00593130311614731,
  height: 0.6588235294117647}
- {id: 3, label: HEAD, length: 0.12323836294602118, volume: 0.13464943342776206, height: 0.7647058823529412}
- {id: 4, label: ARM_A, length: 0.2610092226894056, volume: 0.10605524079320115, height: 0.8400735294117646}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
