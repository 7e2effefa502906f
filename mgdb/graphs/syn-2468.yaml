id: syn-2468
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.21331785549367613, volume: 0.1330960854092527, height: 0.5874316939890709}
- {id: 1, label: LEG_B, length: 0.17812688745986152, volume: 0.09124555160142349,
  height: 0.19672131147540986}
- {id: 2, label: LEG_A, length: 0.11012481756202214, volume: 0.17416370106761567,
  height: 0.43442622950819665}
- {id: 3, label: BODY_ARM, length: 0.06698382801175475, volume: 0.11238434163701068,
  height: 0.591157476403378}
- {id: 4, label: LEG_A, length: 0.2842880100963713, volume: 0.2630604982206406, height: 0.27470093043863536}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.14715860137631415, volume: 0.22604982206405694,
  height: 0.8439890710382513}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
