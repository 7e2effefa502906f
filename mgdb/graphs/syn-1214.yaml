id: syn-1214
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.17469722206561894, volume: 0.1572140173031548, height: 0.5626582278481013}
- {id: 1, label: HEAD, length: 0.08126764886665129, volume: 0.12496722887354716, height: 0.7464135021097045}
- {id: 2, label: BODY, length: 0.07692893793609928, volume: 0.15109674036528883, height: 0.5573839662447256}
- {id: 3, label: ARM_A, length: 0.18948265454007043, volume: 0.10775146377698157,
  height: 0.8341004986574606}
- {id: 4, label: LEG_B, length: 0.23187327241032524, volume: 0.20868653325176967,
  height: 0.22088607594936707}
- {id: 5, label: UNLABELED, length: 0.013360270371373092, volume: 0.004719042209210872,
  height: 0.45569620253164544}
- {id: 6, label: LEG_A, length: 0.2323899938098615, volume: 0.24556497422004722, height: 0.24412296564195288}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
