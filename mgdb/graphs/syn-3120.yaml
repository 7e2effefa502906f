id: syn-3120
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.025890041343516773, volume: 0.0012089157536834155,
  height: 0.9618473895582331}
- {id: 1, label: ARM_B, length: 0.16824606223767793, volume: 0.098753305629014, height: 0.8866052445074417}
- {id: 2, label: UNLABELED, length: 0.0187512763270392, volume: 0.0007555723460521347,
  height: 0.9734939759036144}
- {id: 3, label: LEG_B, length: 0.22435077400997708, volume: 0.249187759727994, height: 0.2673334848829279}
- {id: 4, label: BODY, length: 0.0757779954788266, volume: 0.19312429165092562, height: 0.6693440428380188}
- {id: 5, label: HEAD, length: 0.08133677529812708, volume: 0.11870041556479036, height: 0.9023462270133165}
- {id: 6, label: LEG_A, length: 0.22435077400997708, volume: 0.23981866263694754,
  height: 0.26710616049102065}
- {id: 7, label: ARM_A, length: 0.18129630129485821, volume: 0.09845107669059314,
  height: 0.8448078026391279}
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
