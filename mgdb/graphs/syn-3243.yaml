id: syn-3243
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21929892653331343, volume: 0.10104555638536221,
  height: 0.6268251273344652}
- {id: 1, label: BODY_LEGS, length: 0.42274156802789215, volume: 0.6855862584017924,
  height: 0.3267871170463472}
- {id: 2, label: UNLABELED, length: 0.015359308263801425, volume: 0.0048543689320388345,
  height: 0.6842105263157895}
- {id: 3, label: HEAD, length: 0.11362474476492901, volume: 0.11239731142643763, height: 0.7736842105263159}
- {id: 4, label: ARM_A, length: 0.22897545241006392, volume: 0.09611650485436893,
  height: 0.8424448217317488}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
