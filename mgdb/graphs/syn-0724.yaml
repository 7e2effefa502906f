id: syn-0724
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17781045159336079, volume: 0.10429722470904207,
  height: 0.8570031298904538}
- {id: 1, label: LEG_B, length: 0.23188388874137764, volume: 0.23713070725156668,
  height: 0.2774035517452541}
- {id: 2, label: HEAD, length: 0.07157437651498488, volume: 0.12231423455684871, height: 0.9069416498993964}
- {id: 3, label: LEG_A, length: 0.24029395666631437, volume: 0.2508952551477171, height: 0.28990610328638494}
- {id: 4, label: BODY, length: 0.08456756131077642, volume: 0.1904655326768129, height: 0.6846076458752516}
- {id: 5, label: ARM_A, length: 0.14964227506168376, volume: 0.09098030438675023,
  height: 0.8555123846527442}
- {id: 6, label: UNLABELED, length: 0.0166336381022033, volume: 0.0012309758281110117,
  height: 0.8556338028169014}
- {id: 7, label: UNLABELED, length: 0.027593852009298907, volume: 0.0026857654431512983,
  height: 0.8474178403755869}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
