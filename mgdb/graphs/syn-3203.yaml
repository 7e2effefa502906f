id: syn-3203
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.017308536398008872, volume: 0.0008554985223207341,
  height: 0.7218749999999998}
- {id: 1, label: ARM_B, length: 0.1614961218202324, volume: 0.10468191009488255, height: 0.8023437499999999}
- {id: 2, label: UNLABELED, length: 0.016076194932380238, volume: 0.0006999533364442371,
  height: 0.734375}
- {id: 3, label: LEG_A, length: 0.1937211554618699, volume: 0.20220874163944624, height: 0.4742886178861788}
- {id: 4, label: BODY_LEGS, length: 0.2621875677386213, volume: 0.3205008554985223,
  height: 0.295014880952381}
- {id: 5, label: BODY, length: 0.06198176858885604, volume: 0.1425571628558096, height: 0.7006410256410256}
- {id: 6, label: HEAD, length: 0.07876177409155379, volume: 0.1284803235339866, height: 0.8992647058823529}
- {id: 7, label: ARM_A, length: 0.17754683256934564, volume: 0.09908228340332866,
  height: 0.8607638888888889}
- {id: 8, label: UNLABELED, length: 0.014843853466751588, volume: 0.0003110903717529942,
  height: 0.859375}
- {id: 9, label: UNLABELED, length: 0.0160761949323802, volume: 0.0006221807435059884,
  height: 0.8499999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
