id: syn-2400
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10889486928506963, volume: 0.0798957557706627,
  height: 0.6066176470588236}
- {id: 1, label: BODY, length: 0.07920153281276918, volume: 0.04802680565897245, height: 0.7127851140456181}
- {id: 2, label: ARM_B, length: 0.08063026380880162, volume: 0.06150409530900969,
  height: 0.7852641056422568}
- {id: 3, label: HEAD, length: 0.08510430746335708, volume: 0.15145197319434103, height: 0.8746498599439778}
- {id: 4, label: LEG_B, length: 0.21326122181107024, volume: 0.23090096798212958,
  height: 0.2848297213622291}
- {id: 5, label: LOWBODY, length: 0.06996600424141666, volume: 0.10067014147431125,
  height: 0.632999353587589}
- {id: 6, label: ARM_A, length: 0.1464888681744747, volume: 0.10573343261355177, height: 0.6400290885585003}
- {id: 7, label: LEG_A, length: 0.21645293240304092, volume: 0.2218168279970216, height: 0.25588235294117645}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
