id: syn-3291
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.19164962196548166, volume: 0.10834652793485636,
  height: 0.8490836197021764}
- {id: 1, label: LEG_B, length: 0.2592840570959798, volume: 0.26042373520319684, height: 0.23444062619320344}
- {id: 2, label: BODY, length: 0.07953844988278884, volume: 0.17989896705119504, height: 0.5927835051546392}
- {id: 3, label: HEAD_UPARM, length: 0.24844190679802863, volume: 0.22016135112719593,
  height: 0.7961769759450172}
- {id: 4, label: LEG_A, length: 0.22108596425772103, volume: 0.23116941868355573,
  height: 0.40026893769610034}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
