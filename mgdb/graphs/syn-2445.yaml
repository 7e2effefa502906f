id: syn-2445
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.13619137726258387, volume: 0.09242677189254818,
  height: 0.823926073926074}
- {id: 1, label: BODY, length: 0.0577895160115426, volume: 0.037562604340567615, height: 0.758116883116883}
- {id: 2, label: LEG_B, length: 0.22510636252591812, volume: 0.24624373956594323,
  height: 0.2683982683982684}
- {id: 3, label: LOWBODY, length: 0.06424743403692577, volume: 0.15533464865685231,
  height: 0.6636363636363636}
- {id: 4, label: HEAD, length: 0.08522547046717081, volume: 0.1343906510851419, height: 0.9007936507936507}
- {id: 5, label: LEG_A, length: 0.22510636252591812, volume: 0.23493701623918653,
  height: 0.2683982683982684}
- {id: 6, label: ARM_A, length: 0.15359745594291538, volume: 0.09500682956442556,
  height: 0.867733457019171}
- {id: 7, label: UNLABELED, length: 0.02111383411464869, volume: 0.0012141447867658219,
  height: 0.9166666666666666}
- {id: 8, label: UNLABELED, length: 0.03162218711237664, volume: 0.002883593868568827,
  height: 0.9171304885590601}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
