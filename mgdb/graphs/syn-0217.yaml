id: syn-0217
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.20977407012930266, volume: 0.1850755569403334, height: 0.39003044140030446}
- {id: 1, label: ARM_B, length: 0.18596924114848568, volume: 0.14223399283377475,
  height: 0.7291206363234646}
- {id: 2, label: LOWBODY, length: 0.02312706801976634, volume: 0.03255958872098458,
  height: 0.5593607305936074}
- {id: 3, label: BODY, length: 0.0720239362966874, volume: 0.17370306901386506, height: 0.6852359208523591}
- {id: 4, label: HEAD, length: 0.07476438699953926, volume: 0.10702601651347562, height: 0.9031963470319636}
- {id: 5, label: ARM_A, length: 0.1849993316671267, volume: 0.15111388066677053, height: 0.7291206363234644}
- {id: 6, label: LEG_A, length: 0.23380058118723002, volume: 0.20112167004206263,
  height: 0.2552926525529265}
- {id: 7, label: UNLABELED, length: 0.015541384551861858, volume: 0.007166225268733448,
  height: 0.563165905631659}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
