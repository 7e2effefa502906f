id: syn-0680
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21074710215935197, volume: 0.09192850005551237,
  height: 0.7932159165035877}
- {id: 1, label: BODY_LEGS, length: 0.39828776813873906, volume: 0.688908626623737,
  height: 0.3773972602739726}
- {id: 2, label: UNLABELED, length: 0.020751074385198635, volume: 0.008770955923170865,
  height: 0.7960426179604261}
- {id: 3, label: HEAD, length: 0.09613395193479886, volume: 0.1103586099700233, height: 0.9103065883887802}
- {id: 4, label: ARM_A, length: 0.21478077762291622, volume: 0.09825691129121793,
  height: 0.8447488584474886}
- {id: 5, label: UNLABELED, length: 0.05929932575899524, volume: 0.0017763961363384032,
  height: 0.8297455968688845}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
