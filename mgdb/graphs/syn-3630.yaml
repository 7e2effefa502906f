id: syn-3630
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18640611923331843, volume: 0.10990902385050406,
  height: 0.8237978237978236}
- {id: 1, label: HEAD, length: 0.08435969215671969, volume: 0.14205802803048934, height: 0.8824333561175665}
- {id: 2, label: BODY, length: 0.06755068944298137, volume: 0.15736415047946892, height: 0.6567717996289424}
- {id: 3, label: LEG_B, length: 0.23603909548256957, volume: 0.24606589623801328,
  height: 0.2687312687312686}
- {id: 4, label: ARM_A, length: 0.1643581874373725, volume: 0.10757314974182444, height: 0.8498854087089379}
- {id: 5, label: LEG_A, length: 0.20910184547822852, volume: 0.23426358495205313,
  height: 0.28658008658008655}
- {id: 6, label: UNLABELED, length: 0.02360106329408918, volume: 0.0009220555692156381,
  height: 0.854978354978355}
- {id: 7, label: UNLABELED, length: 0.02858330747472076, volume: 0.0018441111384312763,
  height: 0.8385899814471243}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
