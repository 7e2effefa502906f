id: syn-1639
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23985322184396596, volume: 0.09000888663196648,
  height: 0.8324561403508769}
- {id: 1, label: BODY_LEGS, length: 0.4559318964711811, volume: 0.6703059540434175,
  height: 0.3573517126148705}
- {id: 2, label: UNLABELED, length: 0.018482185800348584, volume: 0.009267487622191189,
  height: 0.7763157894736842}
- {id: 3, label: HEAD_UPARM, length: 0.13035803531443388, volume: 0.14244001523422622,
  height: 0.894736842105263}
- {id: 4, label: ARM_A, length: 0.1553746605700705, volume: 0.08797765646819855, height: 0.724342105263158}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
