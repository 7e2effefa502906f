id: syn-1069
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.037074521426428766, volume: 0.0035001750087504378,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.150460157146552, volume: 0.09940497024851243, height: 0.884830035514967}
- {id: 2, label: UNLABELED, length: 0.019032826472937962, volume: 0.0007000350017500875,
  height: 0.958904109589041}
- {id: 3, label: BODY, length: 0.0679646828234591, volume: 0.19023451172558625, height: 0.6643835616438356}
- {id: 4, label: LEG_B, length: 0.23746854358169453, volume: 0.2409870493524676, height: 0.2567004169148302}
- {id: 5, label: UNLABELED, length: 0.013165030496022214, volume: 0.005162758137906895,
  height: 0.7808219178082191}
- {id: 6, label: HEAD, length: 0.08041179458493825, volume: 0.12443122156107805, height: 0.903303787268332}
- {id: 7, label: LEG_A, length: 0.23440539628283616, volume: 0.23101155057752887,
  height: 0.2567004169148302}
- {id: 8, label: ARM_A, length: 0.16001704718513093, volume: 0.10456772838641931,
  height: 0.8484848484848484}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
