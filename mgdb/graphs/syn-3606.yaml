id: syn-3606
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18526014876339936, volume: 0.11716033097493705,
  height: 0.8484464172479391}
- {id: 1, label: LEG_B, length: 0.23578322312374586, volume: 0.2472118959107807, height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.07147542151138435, volume: 0.16956469600671545, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.0813589317399193, volume: 0.12975176879721792, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.23541766692662255, volume: 0.237558460247032, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.1592509753468442, volume: 0.09815325578606547, height: 0.824171686746988}
- {id: 6, label: UNLABELED, length: 0.03145363258808428, volume: 0.0005995922772514691,
  height: 0.8072289156626506}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
