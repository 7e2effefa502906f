id: syn-2359
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_r+arms_forward+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_r
  left_arm_pose: arms_forward
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.013892971729687368, volume: 0.000529620942725278,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.017298617689041965, volume: 0.0018158432322009535,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.13724105436792317, volume: 0.09306196565029887,
  height: 0.8690476190476192}
- {id: 3, label: UNLABELED, length: 0.012709787445810156, volume: 0.0003783006733751987,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.020036327209462915, volume: 0.001059241885450556,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.2146285869700785, volume: 0.24203677082545208, height: 0.2673572228443448}
- {id: 6, label: BODY, length: 0.06497221166132304, volume: 0.03616554437466899, height: 0.7640977443609022}
- {id: 7, label: LOWBODY, length: 0.06537082050937479, volume: 0.16085344631913445,
  height: 0.665296052631579}
- {id: 8, label: HEAD, length: 0.07407806989891862, volume: 0.1325565559506696, height: 0.8939628482972135}
- {id: 9, label: LEG_A, length: 0.21271248998073838, volume: 0.23810244382235002,
  height: 0.28289473684210525}
- {id: 10, label: ARM_A, length: 0.1670590625376412, volume: 0.09344026632367407,
  height: 0.8405103668261561}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 8]
- [2, 10]
- [5, 7]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 10]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 10]
