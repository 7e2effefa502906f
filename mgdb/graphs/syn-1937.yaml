id: syn-1937
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16842538533163878, volume: 0.11826614341776666,
  height: 0.46614100185528773}
- {id: 1, label: LEG_B, length: 0.14489115894699345, volume: 0.08071708883339278,
  height: 0.13419913419913418}
- {id: 2, label: LEG_A, length: 0.08469758255278692, volume: 0.17142347484837672,
  height: 0.3222016079158936}
- {id: 3, label: HEAD, length: 0.08533634041272528, volume: 0.12103103817338563, height: 0.6875477463712759}
- {id: 4, label: BODY, length: 0.06594488036605851, volume: 0.1559935783089547, height: 0.4743351886209029}
- {id: 5, label: LEG_A, length: 0.22863641425009193, volume: 0.25196218337495535,
  height: 0.19552669552669555}
- {id: 6, label: ARM_A, length: 0.19659738838983645, volume: 0.0997145915090974, height: 0.7667584940312212}
- {id: 7, label: UNLABELED, length: 0.025470849749868615, volume: 0.0008919015340706386,
  height: 0.985930735930736}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
