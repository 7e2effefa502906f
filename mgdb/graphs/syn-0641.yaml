id: syn-0641
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21423958883337973, volume: 0.09125978177008706,
  height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.40488816600139166, volume: 0.6895183511517688,
  height: 0.3773972602739726}
- {id: 2, label: UNLABELED, length: 0.021094959781578923, volume: 0.008707153091590432,
  height: 0.7960426179604261}
- {id: 3, label: HEAD, length: 0.09772707726185578, volume: 0.10878430508100959, height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.2620502081217939, volume: 0.1017304089055439, height: 0.8455790784557907}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
