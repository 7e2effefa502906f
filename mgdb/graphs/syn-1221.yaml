id: syn-1221
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.04431689179086338, volume: 0.00355366027007818,
  height: 0.9667318982387476}
- {id: 1, label: ARM_A, length: 0.17529943304670786, volume: 0.08964108031272208,
  height: 0.8891815946610468}
- {id: 2, label: UNLABELED, length: 0.022750818589776737, volume: 0.000710732054015636,
  height: 0.958904109589041}
- {id: 3, label: BODY_ARM, length: 0.0890464237693852, volume: 0.22983297796730628,
  height: 0.6649543378995433}
- {id: 4, label: LEG_B, length: 0.28385714352449837, volume: 0.25257640369580664,
  height: 0.2567004169148302}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.10453366752609837, volume: 0.19660625444207533,
  height: 0.8962455606291222}
- {id: 6, label: LEG_A, length: 0.28019562175267015, volume: 0.2270788912579957, height: 0.2567004169148302}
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
