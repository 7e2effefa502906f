id: syn-2475
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.12473911151078598, volume: 0.08154244779759183,
  height: 0.6102941176470588}
- {id: 1, label: BODY, length: 0.08763666245800347, volume: 0.048696844993141294,
  height: 0.7135854341736694}
- {id: 2, label: ARM_A, length: 0.08659815602207128, volume: 0.0636335924401768, height: 0.7860644257703082}
- {id: 3, label: UNLABELED, length: 0.01694202057120592, volume: 0.009144947416552356,
  height: 0.7467320261437909}
- {id: 4, label: LEG_B, length: 0.24481562699406603, volume: 0.22092668800487733,
  height: 0.27881558028616843}
- {id: 5, label: BODY_ARM, length: 0.07560958732187499, volume: 0.13404968754762994,
  height: 0.6381302521008404}
- {id: 6, label: HEAD_UPARM, length: 0.10800778855194623, volume: 0.20431336686480722,
  height: 0.8676470588235294}
- {id: 7, label: LEG_A, length: 0.255651046570046, volume: 0.2376924249352233, height: 0.2605810616929698}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
