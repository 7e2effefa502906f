id: syn-3631
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: UNLABELED, length: 0.018742150419621503, volume: 0.0012967765839199702,
  height: 0.6772151898734176}
- {id: 1, label: ARM_B, length: 0.15928355536500813, volume: 0.0955909596146721, height: 0.8016877637130801}
- {id: 2, label: UNLABELED, length: 0.015929661711734842, volume: 0.00043225886130665673,
  height: 0.6772151898734176}
- {id: 3, label: BODY, length: 0.0181110365272939, volume: 0.018278374706681484, height: 0.790084388185654}
- {id: 4, label: HEAD, length: 0.07635525340391848, volume: 0.12652834383104855, height: 0.9050632911392404}
- {id: 5, label: LOWBODY, length: 0.06256481188637542, volume: 0.11973570458194392,
  height: 0.6905766526019689}
- {id: 6, label: BODY_LEGS, length: 0.2468915642062861, volume: 0.31023835988637766,
  height: 0.29257224743252913}
- {id: 7, label: ARM_A, length: 0.1564253875413227, volume: 0.10596517228603186, height: 0.8594808847973402}
- {id: 8, label: LEG_A, length: 0.19509510509534758, volume: 0.21816722242805975,
  height: 0.4778481012658228}
- {id: 9, label: UNLABELED, length: 0.01874215041962154, volume: 0.0007410151908114116,
  height: 0.8639240506329112}
- {id: 10, label: UNLABELED, length: 0.03185932342346976, volume: 0.003025812029146597,
  height: 0.860759493670886}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 9]
- [7, 10]
- [9, 10]
