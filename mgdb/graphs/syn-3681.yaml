id: syn-3681
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.133861864611203, volume: 0.11301809690601283, height: 0.636029411764706}
- {id: 1, label: LEG_B, length: 0.3078195972435571, volume: 0.27688266199649736, height: 0.2473323170731707}
- {id: 2, label: BODY_ARM, length: 0.07857731824769618, volume: 0.10350262697022766,
  height: 0.578125}
- {id: 3, label: HEAD_UPARM, length: 0.15541454522594114, volume: 0.2398131932282545,
  height: 0.8359375}
- {id: 4, label: LEG_A, length: 0.32432667467160253, volume: 0.2667834208990076, height: 0.24925595238095233}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
