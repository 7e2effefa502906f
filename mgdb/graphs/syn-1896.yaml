id: syn-1896
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.0221829937994643, volume: 0.0013442150744119058,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.01683287817242464, volume: 0.0007681228996639462,
  height: 0.9675324675324675}
- {id: 2, label: ARM_B, length: 0.15519619855552105, volume: 0.08545367258761402,
  height: 0.8936507936507935}
- {id: 3, label: HEAD, length: 0.07731049367479866, volume: 0.114258281325012, height: 0.902056277056277}
- {id: 4, label: LEG_B, length: 0.23890992803892896, volume: 0.2525204032645223, height: 0.26785714285714285}
- {id: 5, label: BODY, length: 0.014805594260935744, volume: 0.011329812770043206,
  height: 0.7806637806637805}
- {id: 6, label: LOWBODY, length: 0.06594137939365714, volume: 0.18329332693230915,
  height: 0.6688311688311689}
- {id: 7, label: LEG_A, length: 0.23851866239327618, volume: 0.242918867018723, height: 0.26785714285714285}
- {id: 8, label: ARM_A, length: 0.1703018717109934, volume: 0.10811329812770043, height: 0.8414820473644005}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
