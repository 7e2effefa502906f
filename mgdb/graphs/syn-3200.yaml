id: syn-3200
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.025956649684528744, volume: 0.002237999691310387,
  height: 0.5909090909090909}
- {id: 1, label: UNLABELED, length: 0.014757998986198017, volume: 0.0008488964346349745,
  height: 0.6038961038961038}
- {id: 2, label: ARM_B, length: 0.12627412477453637, volume: 0.08465812625405154,
  height: 0.768065268065268}
- {id: 3, label: BODY, length: 0.022354982083367378, volume: 0.022302824509955237,
  height: 0.7939393939393941}
- {id: 4, label: HEAD, length: 0.06269272395668571, volume: 0.11591294952924834, height: 0.9152752009894864}
- {id: 5, label: LOWBODY, length: 0.06615069252052663, volume: 0.17703349282296652,
  height: 0.6753246753246753}
- {id: 6, label: LEG_B, length: 0.21587898544477305, volume: 0.2305139682049699, height: 0.2859906051395413}
- {id: 7, label: LEG_A, length: 0.2290872679576341, volume: 0.25374286155270875, height: 0.2872421695951107}
- {id: 8, label: ARM_A, length: 0.17030822710732785, volume: 0.10989350208365488,
  height: 0.8610038610038608}
- {id: 9, label: UNLABELED, length: 0.014757998986197993, volume: 0.0006173792251890724,
  height: 0.8636363636363635}
- {id: 10, label: UNLABELED, length: 0.014495538294303414, volume: 0.0003086896125945362,
  height: 0.8652597402597401}
- {id: 11, label: UNLABELED, length: 0.010936190006436152, volume: 0.0005402068220404383,
  height: 0.8679653679653678}
- {id: 12, label: UNLABELED, length: 0.026348620197484615, volume: 0.001389103256675413,
  height: 0.8545454545454544}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [8, 9]
- [8, 11]
- [9, 11]
- [10, 11]
- [10, 12]
- [11, 12]
