id: syn-2457
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1375483927220206, volume: 0.1253087805973501, height: 0.5287878787878788}
- {id: 1, label: LEG_B, length: 0.177895755273286, volume: 0.09454300471592185, height: 0.30888888888888877}
- {id: 2, label: LEG_A, length: 0.07165060684343745, volume: 0.1277790253761509, height: 0.4555555555555555}
- {id: 3, label: LOWBODY, length: 0.07398999091738588, volume: 0.13219552361703718,
  height: 0.5722222222222221}
- {id: 4, label: BODY, length: 0.016712424774718453, volume: 0.012276367991616138,
  height: 0.6555555555555556}
- {id: 5, label: HEAD_UPARM, length: 0.09166917017885541, volume: 0.1552511415525114,
  height: 0.7555555555555554}
- {id: 6, label: ARM_A, length: 0.1862981961925181, volume: 0.10801706714574444, height: 0.8333333333333331}
- {id: 7, label: LEG_A, length: 0.2442354630977781, volume: 0.24462908900366792, height: 0.23958333333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
