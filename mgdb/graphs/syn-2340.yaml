id: syn-2340
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16675569995489103, volume: 0.1294539321104786, height: 0.4844074844074843}
- {id: 1, label: LEG_B, length: 0.1410573066325314, volume: 0.09009768782064798, height: 0.16216216216216217}
- {id: 2, label: LEG_A, length: 0.07923734806154283, volume: 0.15180265654648958,
  height: 0.3534303534303534}
- {id: 3, label: BODY, length: 0.062395507442171164, volume: 0.12481551760489142,
  height: 0.48648648648648646}
- {id: 4, label: UNLABELED, length: 0.014476832076982526, volume: 0.009487666034155599,
  height: 0.581081081081081}
- {id: 5, label: LEG_A, length: 0.22972675626824493, volume: 0.2623515355963174, height: 0.22937411095305832}
- {id: 6, label: HEAD, length: 0.09683735617524993, volume: 0.1353573687539532, height: 0.7094594594594595}
- {id: 7, label: ARM_A, length: 0.2095131933883863, volume: 0.09663363553306627, height: 0.8091728091728093}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
