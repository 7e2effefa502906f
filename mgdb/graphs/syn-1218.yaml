id: syn-1218
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.20410509851691866, volume: 0.13673723536737234,
  height: 0.5665204678362572}
- {id: 1, label: LEG_B, length: 0.19457757756593239, volume: 0.08476546284765463,
  height: 0.1630409356725146}
- {id: 2, label: LEG_A, length: 0.10212189577684355, volume: 0.1817351598173516, height: 0.42007797270955166}
- {id: 3, label: BODY_ARM, length: 0.06676444521117059, volume: 0.10178497301784974,
  height: 0.5800106326422115}
- {id: 4, label: LEG_A, length: 0.2949676344591072, volume: 0.2593607305936073, height: 0.24608819345661456}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.1374633484700276, volume: 0.23561643835616441,
  height: 0.8417974761465066}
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
