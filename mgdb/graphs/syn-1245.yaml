id: syn-1245
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+t_pose+hand_on_belly_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: t_pose
  left_arm_pose: hand_on_belly_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.04395583504651762, volume: 0.0035612535612535613,
  height: 0.9667318982387476}
- {id: 1, label: ARM_A, length: 0.17838670855754915, volume: 0.1022079772079772, height: 0.884830035514967}
- {id: 2, label: UNLABELED, length: 0.02256546406333589, volume: 0.0007122507122507122,
  height: 0.958904109589041}
- {id: 3, label: BODY_ARM, length: 0.08468925766227724, volume: 0.2045940170940171,
  height: 0.6643835616438356}
- {id: 4, label: LEG_B, length: 0.28154451436756434, volume: 0.2531160968660969, height: 0.2567004169148302}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.11094539670857034, volume: 0.208244301994302,
  height: 0.8896899783705841}
- {id: 6, label: LEG_A, length: 0.2779128235941853, volume: 0.22756410256410256, height: 0.2567004169148302}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
