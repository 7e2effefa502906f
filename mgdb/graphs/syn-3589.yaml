id: syn-3589
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.025929479940563997, volume: 0.0024682651622002817,
  height: 0.5662650602409639}
- {id: 1, label: ARM_B, length: 0.13091601095873073, volume: 0.10472496473906912,
  height: 0.7014143530644316}
- {id: 2, label: UNLABELED, length: 0.01577571250581975, volume: 0.0005289139633286319,
  height: 0.5903614457831325}
- {id: 3, label: LEG_B, length: 0.23123332451011036, volume: 0.22755054066760694,
  height: 0.3937702027622686}
- {id: 4, label: BODY, length: 0.07543779771886788, volume: 0.13951574988246354, height: 0.6694277108433736}
- {id: 5, label: HEAD, length: 0.09423005532364272, volume: 0.15250352609308887, height: 0.8909321496512366}
- {id: 6, label: LEG_A, length: 0.2589769368301262, volume: 0.26245886224729664, height: 0.27247451343836876}
- {id: 7, label: ARM_A, length: 0.1675006822121382, volume: 0.11024917724494593, height: 0.6767068273092368}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
