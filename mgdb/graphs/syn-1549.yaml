id: syn-1549
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15901826640805283, volume: 0.09898167006109981,
  height: 0.7318913480885312}
- {id: 1, label: LEG_B, length: 0.2415765904715205, volume: 0.23380855397148678, height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.07815531623258505, volume: 0.21765105227427023, height: 0.6332504832919084}
- {id: 3, label: UNLABELED, length: 0.01330426122766298, volume: 0.008553971486761713,
  height: 0.7605633802816901}
- {id: 4, label: HEAD, length: 0.08126221365506443, volume: 0.1125594025797692, height: 0.8873239436619719}
- {id: 5, label: LEG_A, length: 0.23661393483208032, volume: 0.2464358452138493, height: 0.2856380708493385}
- {id: 6, label: ARM_A, length: 0.19006941717303405, volume: 0.08200950441276308,
  height: 0.8115721355157977}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
