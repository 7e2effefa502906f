id: syn-0216
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.21472627512045925, volume: 0.208755692669311, height: 0.23196881091617924}
- {id: 1, label: ARM_B, length: 0.19796180801466962, volume: 0.14411635081533714,
  height: 0.6518640350877192}
- {id: 2, label: LOWBODY, length: 0.014133099535793631, volume: 0.012340237990304098,
  height: 0.456140350877193}
- {id: 3, label: BODY, length: 0.07668367060070909, volume: 0.18510356985456147, height: 0.5976608187134502}
- {id: 4, label: HEAD, length: 0.07668367060070908, volume: 0.10401057734684882, height: 0.8760233918128657}
- {id: 5, label: UNLABELED, length: 0.014133099535793638, volume: 0.008520640517114734,
  height: 0.45614035087719296}
- {id: 6, label: ARM_A, length: 0.19796180801466967, volume: 0.13500807991773173,
  height: 0.6518640350877194}
- {id: 7, label: LEG_A, length: 0.20771656857719595, volume: 0.20214485088879094,
  height: 0.23196881091617924}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
