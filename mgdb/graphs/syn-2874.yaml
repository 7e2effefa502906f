id: syn-2874
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.18919886040169945, volume: 0.09407281115234178,
  height: 0.6536458333333334}
- {id: 1, label: LEG_B, length: 0.30271083479213834, volume: 0.25704543175208105,
  height: 0.2452445652173912}
- {id: 2, label: BODY_ARM, length: 0.09274307699062373, volume: 0.23387824691605655,
  height: 0.6099877450980392}
- {id: 3, label: HEAD_UPARM, length: 0.10507714420501942, volume: 0.1588606960184535,
  height: 0.8746936274509803}
- {id: 4, label: LEG_A, length: 0.31027008361051917, volume: 0.25614281416106705,
  height: 0.24524456521739127}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
