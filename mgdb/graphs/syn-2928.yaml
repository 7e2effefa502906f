id: syn-2928
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2316485388568658, volume: 0.2504303797468354, height: 0.2184480676328502}
- {id: 1, label: ARM_A, length: 0.19034019117516537, volume: 0.10886075949367088,
  height: 0.7958333333333333}
- {id: 2, label: LOWBODY, length: 0.0656206675013895, volume: 0.04435443037974683,
  height: 0.47061965811965817}
- {id: 3, label: BODY, length: 0.06117084596036403, volume: 0.13164556962025314, height: 0.5412037037037036}
- {id: 4, label: LEG_A, length: 0.24036653272824782, volume: 0.23929113924050635,
  height: 0.21814613526570042}
- {id: 5, label: HEAD_UPARM, length: 0.21085322377796753, volume: 0.22541772151898737,
  height: 0.7990956072351421}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
