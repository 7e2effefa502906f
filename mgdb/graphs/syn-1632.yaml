id: syn-1632
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.28120169589534894, volume: 0.19236301817706292,
  height: 0.24149776709034698}
- {id: 1, label: ARM_A, length: 0.23387959521760188, volume: 0.16032431018700147,
  height: 0.6866887600110465}
- {id: 2, label: BODY_ARM, length: 0.09512463070230123, volume: 0.2289786844514189,
  height: 0.6264671361502347}
- {id: 3, label: HEAD_UPARM, length: 0.11109616216793343, volume: 0.1781090623774029,
  height: 0.8729923400049421}
- {id: 4, label: LEG_A, length: 0.2786979160168145, volume: 0.2402249248071139, height: 0.28553137003841234}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
