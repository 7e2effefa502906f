id: syn-1613
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17702056407914424, volume: 0.1042296072507553, height: 0.7696629213483144}
- {id: 1, label: LOWBODY, length: 0.07676931646751357, volume: 0.1760505355671519,
  height: 0.5842696629213484}
- {id: 2, label: BODY, length: 0.018574364332393744, volume: 0.018950837681955508,
  height: 0.6797752808988764}
- {id: 3, label: HEAD, length: 0.0865876414827972, volume: 0.11219445207360616, height: 0.7808988764044943}
- {id: 4, label: LEG_B, length: 0.25571730819118826, volume: 0.2613293051359517, height: 0.2280237937871778}
- {id: 5, label: ARM_A, length: 0.174237568663768, volume: 0.08157099697885198, height: 0.8576779026217227}
- {id: 6, label: LEG_A, length: 0.21109323678319494, volume: 0.24567426531172756,
  height: 0.4107974787613045}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
