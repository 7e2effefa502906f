id: syn-2461
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03132671722242469, volume: 0.0025864095932283094,
  height: 0.7240740740740741}
- {id: 1, label: ARM_B, length: 0.16558788815216358, volume: 0.09271886511482091,
  height: 0.7100358422939069}
- {id: 2, label: UNLABELED, length: 0.018772395817077854, volume: 0.0006270083862371659,
  height: 0.7416666666666666}
- {id: 3, label: BODY, length: 0.0850571909022195, volume: 0.17211380202210205, height: 0.5780246913580247}
- {id: 4, label: HEAD, length: 0.08707394712845902, volume: 0.12234501136452701, height: 0.7604166666666666}
- {id: 5, label: LEG_B, length: 0.225622525492047, volume: 0.25072497844658675, height: 0.23412135539795106}
- {id: 6, label: ARM_A, length: 0.17909029228469237, volume: 0.11623167959871464,
  height: 0.8333333333333331}
- {id: 7, label: LEG_A, length: 0.2074690430009159, volume: 0.24265224547378325, height: 0.4056481481481481}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [5, 7]
