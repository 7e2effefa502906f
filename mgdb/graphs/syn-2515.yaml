id: syn-2515
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16777786770213202, volume: 0.112813995215311, height: 0.844857844857845}
- {id: 1, label: LEG_B, length: 0.22095043928392344, volume: 0.24327153110047844,
  height: 0.2683982683982684}
- {id: 2, label: LOWBODY, length: 0.060945473310256806, volume: 0.1375598086124402,
  height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09086769729948362, volume: 0.13060705741626794, height: 0.894736842105263}
- {id: 4, label: UNLABELED, length: 0.012114316202999555, volume: 0.007027511961722488,
  height: 0.5584415584415584}
- {id: 5, label: BODY, length: 0.019129149626257832, volume: 0.010989832535885168,
  height: 0.7792207792207791}
- {id: 6, label: LEG_A, length: 0.2084650375510744, volume: 0.1954994019138756, height: 0.25550536420101627}
- {id: 7, label: ARM_A, length: 0.17325871972641185, volume: 0.12985944976076555,
  height: 0.7235023041474654}
- {id: 8, label: LOWBODY, length: 0.04649129929746039, volume: 0.032371411483253586,
  height: 0.7532467532467533}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
