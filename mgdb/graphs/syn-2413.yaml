id: syn-2413
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose+knee_raised_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
  left_arm_pose: knee_raised_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02572096643334553, volume: 0.0014385221078134463,
  height: 0.9588744588744588}
- {id: 1, label: ARM_B, length: 0.16552307070644917, volume: 0.10213506965475469,
  height: 0.8887987012987012}
- {id: 2, label: UNLABELED, length: 0.020176410085063684, volume: 0.0008328285887341005,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.22497951688939755, volume: 0.24568443367655965,
  height: 0.2683982683982684}
- {id: 4, label: LOWBODY, length: 0.0630792260538059, volume: 0.1577831617201696,
  height: 0.6632034632034631}
- {id: 5, label: BODY, length: 0.04526317953528823, volume: 0.03876438522107813, height: 0.7727272727272727}
- {id: 6, label: HEAD, length: 0.08868787263816881, volume: 0.13552392489400364, height: 0.894736842105263}
- {id: 7, label: LEG_A, length: 0.22497951688939755, volume: 0.23425196850393698,
  height: 0.2683982683982684}
- {id: 8, label: ARM_A, length: 0.14159024076908344, volume: 0.08358570563294972,
  height: 0.8236763236763237}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
