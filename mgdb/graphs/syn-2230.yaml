id: syn-2230
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17706470175577882, volume: 0.11075229357798166,
  height: 0.6774193548387096}
- {id: 1, label: LEG_B, length: 0.24908139892148165, volume: 0.2528440366972477, height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.0751275704667679, volume: 0.16990825688073394, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09931971839468513, volume: 0.14671559633027523, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.24908139892148165, volume: 0.21592660550458717,
  height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.15032521153980488, volume: 0.10385321100917431,
  height: 0.6888311688311688}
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
