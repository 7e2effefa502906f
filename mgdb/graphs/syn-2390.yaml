id: syn-2390
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02487211585552479, volume: 0.0007690694259945465,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.2031634152100019, volume: 0.10550234216597916, height: 0.7826797385620915}
- {id: 2, label: LEG_A, length: 0.22379160016859495, volume: 0.2683353142697336, height: 0.252262443438914}
- {id: 3, label: HEAD, length: 0.10399217582147748, volume: 0.13759351185066068, height: 0.7639318885448917}
- {id: 4, label: BODY, length: 0.05892080445199615, volume: 0.11480109068027686, height: 0.5232843137254901}
- {id: 5, label: ARM_A, length: 0.16744215095733395, volume: 0.13095154862616235,
  height: 0.5271493212669682}
- {id: 6, label: LEG_A, length: 0.0756025925844539, volume: 0.15269523876109906, height: 0.3860294117647058}
- {id: 7, label: LEG_B, length: 0.14221514495061688, volume: 0.08935188422009369,
  height: 0.17647058823529416}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
