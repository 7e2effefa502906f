id: syn-0656
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18700803969985458, volume: 0.10337529241394676,
  height: 0.8930842607313194}
- {id: 1, label: LEG_B, length: 0.25373575654475566, volume: 0.24484794474768856,
  height: 0.2723787617404637}
- {id: 2, label: BODY, length: 0.06738334133865877, volume: 0.18625375960788684, height: 0.675075075075075}
- {id: 3, label: UNLABELED, length: 0.013653042029670553, volume: 0.0064609557758716725,
  height: 0.7837837837837838}
- {id: 4, label: HEAD, length: 0.07947133567176531, volume: 0.11986186922134344, height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.2603107824621211, volume: 0.24406817422301438, height: 0.26596161378770067}
- {id: 6, label: ARM_A, length: 0.138437702253174, volume: 0.09513200401024842, height: 0.7573443008225618}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
