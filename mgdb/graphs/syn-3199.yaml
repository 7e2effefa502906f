id: syn-3199
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026570981285216413, volume: 0.0025093148809976424,
  height: 0.93125}
- {id: 1, label: ARM_B, length: 0.15208920940631102, volume: 0.09543000532278914,
  height: 0.8818548387096776}
- {id: 2, label: UNLABELED, length: 0.01875266210779209, volume: 0.00106455782830203,
  height: 0.925}
- {id: 3, label: LEG_B, length: 0.2349031382800833, volume: 0.24667325678655613, height: 0.27033333333333337}
- {id: 4, label: BODY, length: 0.07633048558085385, volume: 0.20211390768762832, height: 0.6814814814814816}
- {id: 5, label: HEAD, length: 0.1094474162363584, volume: 0.120675233822523, height: 0.9239130434782612}
- {id: 6, label: ARM_A, length: 0.15082204993663145, volume: 0.09900387803208881,
  height: 0.8335937499999999}
- {id: 7, label: LEG_A, length: 0.23108405716675334, volume: 0.23252984563911488,
  height: 0.275354609929078}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
