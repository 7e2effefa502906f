id: syn-3621
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16815137437290145, volume: 0.09427856139708127,
  height: 0.7175324675324675}
- {id: 1, label: LEG_B, length: 0.22788068305574857, volume: 0.222385052207364, height: 0.2508172100008835}
- {id: 2, label: BODY, length: 0.02166857293018812, volume: 0.020028088172436953,
  height: 0.7792207792207791}
- {id: 3, label: HEAD, length: 0.074541401056543, volume: 0.12731269463271663, height: 0.9025974025974025}
- {id: 4, label: LOWBODY, length: 0.07089179056687277, volume: 0.17390242413140378,
  height: 0.6617604617604618}
- {id: 5, label: LEG_A, length: 0.22061493195786405, volume: 0.2560908591317091, height: 0.2979644469006172}
- {id: 6, label: ARM_A, length: 0.16337841793352728, volume: 0.103254564328021, height: 0.8498854087089379}
- {id: 7, label: UNLABELED, length: 0.02391242712642668, volume: 0.0009159186664224216,
  height: 0.854978354978355}
- {id: 8, label: UNLABELED, length: 0.028960400999928127, volume: 0.0018318373328448433,
  height: 0.8385899814471243}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
