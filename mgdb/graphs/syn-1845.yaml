id: syn-1845
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1892645434720405, volume: 0.11330521472392639, height: 0.609715796430932}
- {id: 1, label: HEAD, length: 0.08848616677975786, volume: 0.11848159509202455, height: 0.7752808988764044}
- {id: 2, label: LOWBODY, length: 0.06983317078339793, volume: 0.17407975460122702,
  height: 0.5842696629213484}
- {id: 3, label: BODY, length: 0.01168780695468513, volume: 0.012461656441717792,
  height: 0.6741573033707865}
- {id: 4, label: ARM_A, length: 0.15690136880795455, volume: 0.0910659509202454, height: 0.842696629213483}
- {id: 5, label: LEG_B, length: 0.23369972863302738, volume: 0.22728144171779144,
  height: 0.3501437157042069}
- {id: 6, label: LEG_A, length: 0.25012721456913667, volume: 0.2633243865030675, height: 0.23303370786516853}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
