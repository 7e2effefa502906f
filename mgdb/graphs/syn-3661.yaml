id: syn-3661
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_r+reach_side_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_r
  left_arm_pose: reach_side_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.025160248527485222, volume: 0.0026558821754089456,
  height: 0.4230324074074074}
- {id: 1, label: LOWARM_A, length: 0.07089819719463845, volume: 0.01581457113538963,
  height: 0.5168650793650793}
- {id: 2, label: UNLABELED, length: 0.0177941297540084, volume: 0.0016297458803645804,
  height: 0.4652777777777778}
- {id: 3, label: LOWBODY, length: 0.046215561971841665, volume: 0.022997525200700187,
  height: 0.607638888888889}
- {id: 4, label: ARM_B, length: 0.04392156973529841, volume: 0.03573368745095672,
  height: 0.6226851851851851}
- {id: 5, label: BODY, length: 0.0335344411477295, volume: 0.03609585320214885, height: 0.6432291666666666}
- {id: 6, label: LOWBODY, length: 0.06838364307829553, volume: 0.17806482766946338,
  height: 0.546875}
- {id: 7, label: UNLABELED, length: 0.012805978771694943, volume: 0.005855012977606084,
  height: 0.6377314814814815}
- {id: 8, label: HEAD, length: 0.07952706274154357, volume: 0.12675801291724512, height: 0.7393790849673203}
- {id: 9, label: LEG_B, length: 0.22548868656832866, volume: 0.2396330053721253, height: 0.21139705882352935}
- {id: 10, label: ARM_A, length: 0.17157095074130022, volume: 0.10098388362407196,
  height: 0.8280228758169934}
- {id: 11, label: LEG_A, length: 0.2046995297678355, volume: 0.23377799239451924,
  height: 0.235054347826087}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 9]
- [6, 11]
- [7, 8]
- [7, 10]
- [8, 10]
- [9, 11]
