id: syn-0268
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.19268474009188402, volume: 0.09858518964479229,
  height: 0.48373590982286646}
- {id: 1, label: LEG_B, length: 0.13638001787081597, volume: 0.07028898254063817,
  height: 0.11993278722957362}
- {id: 2, label: LEG_A, length: 0.09611067455559492, volume: 0.1848284166164961, height: 0.3268921095008051}
- {id: 3, label: UNLABELED, length: 0.012964991881723172, volume: 0.005418422636965684,
  height: 0.6231884057971014}
- {id: 4, label: HEAD, length: 0.07243860123327739, volume: 0.1041541240216737, height: 0.7318840579710145}
- {id: 5, label: BODY, length: 0.07780887670674426, volume: 0.19400963275135463, height: 0.5}
- {id: 6, label: LEG_A, length: 0.2263830118317103, volume: 0.24473208910295005, height: 0.20175438596491221}
- {id: 7, label: ARM_A, length: 0.18522908582824982, volume: 0.09798314268512945,
  height: 0.7984189723320159}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]
