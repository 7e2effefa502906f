id: syn-1113
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.03682732646147474, volume: 0.0035081564637782846,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.1529100507272768, volume: 0.1042799508858095, height: 0.884830035514967}
- {id: 2, label: UNLABELED, length: 0.018905924797826924, volume: 0.0007016312927556568,
  height: 0.958904109589041}
- {id: 3, label: LEG_B, length: 0.23588521826689995, volume: 0.24241361164707945,
  height: 0.2567004169148302}
- {id: 4, label: BODY, length: 0.0658313352514229, volume: 0.17926679529907033, height: 0.6584474885844751}
- {id: 5, label: HEAD, length: 0.08750781811124968, volume: 0.13366076126995263, height: 0.895738203957382}
- {id: 6, label: LEG_A, length: 0.23284249455167957, volume: 0.23136291878617787,
  height: 0.2567004169148302}
- {id: 7, label: ARM_A, length: 0.16928983183216947, volume: 0.10480617435537623,
  height: 0.8410128684101287}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
