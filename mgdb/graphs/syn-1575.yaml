id: syn-1575
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_A, length: 0.21800636708394308, volume: 0.2523245446439944, height: 0.21705426356589144}
- {id: 1, label: LOWBODY, length: 0.041202676211807586, volume: 0.04840147751878742,
  height: 0.46689113355780015}
- {id: 2, label: LOWBODY, length: 0.05606279827792424, volume: 0.13603362628964463,
  height: 0.5598290598290597}
- {id: 3, label: LOWBODY, length: 0.013675075720005803, volume: 0.011208763214877087,
  height: 0.441077441077441}
- {id: 4, label: ARM_B, length: 0.1864817773732943, volume: 0.10597376130429247, height: 0.7925084175084175}
- {id: 5, label: LEG_A, length: 0.09420254755451224, volume: 0.16762195898611643,
  height: 0.35858585858585856}
- {id: 6, label: BODY, length: 0.014149094258450158, volume: 0.018596357151955168,
  height: 0.6683501683501682}
- {id: 7, label: HEAD, length: 0.07858748179710098, volume: 0.10852120748949179, height: 0.8099747474747475}
- {id: 8, label: ARM_A, length: 0.1742277623983251, volume: 0.0881416380078971, height: 0.5132358063392546}
- {id: 9, label: LEG_B, length: 0.12340441932463628, volume: 0.06317666539294359,
  height: 0.12237762237762238}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
