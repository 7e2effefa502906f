id: syn-1205
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.14879438140930118, volume: 0.12349764849329384,
  height: 0.5360071301247773}
- {id: 1, label: LEG_B, length: 0.16247928469551384, volume: 0.09719561052081518,
  height: 0.31809954751131225}
- {id: 2, label: LEG_A, length: 0.0706641265150539, volume: 0.11513673576032049, height: 0.45668449197860966}
- {id: 3, label: LOWBODY, length: 0.07439030441225172, volume: 0.13865180282180806,
  height: 0.5767722473604827}
- {id: 4, label: BODY, length: 0.01833318892117015, volume: 0.016721825465946697,
  height: 0.6679738562091503}
- {id: 5, label: HEAD_UPARM, length: 0.09482929626842337, volume: 0.15110607908029958,
  height: 0.7705882352941177}
- {id: 6, label: ARM_A, length: 0.16881229755408936, volume: 0.10033095279568019,
  height: 0.8411764705882354}
- {id: 7, label: LEG_A, length: 0.26169712022419644, volume: 0.2573593450618359, height: 0.24245524296675192}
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
