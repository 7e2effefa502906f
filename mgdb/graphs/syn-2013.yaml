id: syn-2013
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17165497247561934, volume: 0.11638815596599239,
  height: 0.7707865168539324}
- {id: 1, label: HEAD, length: 0.09223053559146178, volume: 0.12703996872862308, height: 0.7752808988764044}
- {id: 2, label: LOWBODY, length: 0.07131606366673302, volume: 0.1635883905013193,
  height: 0.5842696629213484}
- {id: 3, label: BODY, length: 0.01207370564863881, volume: 0.011922212449916937,
  height: 0.6741573033707865}
- {id: 4, label: ARM_A, length: 0.16208181314086395, volume: 0.09049154695592691,
  height: 0.842696629213483}
- {id: 5, label: LEG_B, length: 0.2635997653063659, volume: 0.25339587608716896, height: 0.22868473231989425}
- {id: 6, label: LEG_A, length: 0.2270431441703172, volume: 0.23717384931105248, height: 0.395456765999023}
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
