id: syn-2002
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17303991752864037, volume: 0.10933154310923565,
  height: 0.8414820473644005}
- {id: 1, label: LEG_B, length: 0.24275102692227798, volume: 0.2524215977750072, height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07041885453754046, volume: 0.17886256833221448, height: 0.6688311688311689}
- {id: 3, label: UNLABELED, length: 0.015043632721914776, volume: 0.007288769540615711,
  height: 0.7806637806637805}
- {id: 4, label: HEAD, length: 0.07853742520726864, volume: 0.1154694543013331, height: 0.902056277056277}
- {id: 5, label: LEG_A, length: 0.24235347066305815, volume: 0.24263930181260193,
  height: 0.26785714285714285}
- {id: 6, label: ARM_A, length: 0.17785567241929975, volume: 0.09398676512899205,
  height: 0.8722287813196903}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
