id: syn-3282
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.20698506256153754, volume: 0.2237164722490527, height: 0.40932962619709606}
- {id: 1, label: ARM_B, length: 0.16656105908905106, volume: 0.10669440523070065,
  height: 0.7026816945200155}
- {id: 2, label: BODY, length: 0.07865213123406138, volume: 0.16531688832751318, height: 0.681392235609103}
- {id: 3, label: LOWBODY, length: 0.010912055423354975, volume: 0.01099635931347054,
  height: 0.570281124497992}
- {id: 4, label: HEAD, length: 0.07876883422274683, volume: 0.11895385987071848, height: 0.9029057406094968}
- {id: 5, label: ARM_A, length: 0.21244787980268173, volume: 0.1606360056467791, height: 0.7317691819911226}
- {id: 6, label: LEG_A, length: 0.24567297766656654, volume: 0.21368600936176538,
  height: 0.2618164967562558}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
