id: syn-0819
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1558492010704544, volume: 0.09805013927576603, height: 0.888888888888889}
- {id: 1, label: LEG_B, length: 0.2371765546649077, volume: 0.22150417827298052, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08350072169850034, volume: 0.2102506963788301, height: 0.6666666666666666}
- {id: 3, label: UNLABELED, length: 0.015161809179691165, volume: 0.006908077994428971,
  height: 0.79320987654321}
- {id: 4, label: HEAD, length: 0.070240441910067, volume: 0.1098607242339833, height: 0.9090608465608466}
- {id: 5, label: LOWBODY, length: 0.010721018086016049, volume: 0.012479108635097495,
  height: 0.5462962962962963}
- {id: 6, label: LEG_A, length: 0.23361007265255898, volume: 0.1925348189415042, height: 0.253875968992248}
- {id: 7, label: ARM_A, length: 0.19374018073780433, volume: 0.1484122562674095, height: 0.7281959378733572}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
