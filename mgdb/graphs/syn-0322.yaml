id: syn-0322
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1873465088882928, volume: 0.14400504175200882, height: 0.6833746898263029}
- {id: 1, label: LEG_B, length: 0.21641665958686485, volume: 0.19820387584685678,
  height: 0.23461538461538461}
- {id: 2, label: UNLABELED, length: 0.015729802293888952, volume: 0.009768394517094691,
  height: 0.49401709401709404}
- {id: 3, label: BODY, length: 0.07394692020212489, volume: 0.18638726957617774, height: 0.631111111111111}
- {id: 4, label: HEAD, length: 0.07647554807611123, volume: 0.11296675594769182, height: 0.8836538461538461}
- {id: 5, label: LEG_A, length: 0.23109447298410027, volume: 0.24657318418150306,
  height: 0.2576312576312575}
- {id: 6, label: ARM_A, length: 0.17289770809815994, volume: 0.09847171892232551,
  height: 0.7709401709401706}
- {id: 7, label: UNLABELED, length: 0.02609237987045713, volume: 0.0036237592563415784,
  height: 0.6871794871794872}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
