id: syn-3420
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.023831683418444678, volume: 0.0013891405447846832,
  height: 0.9777777777777779}
- {id: 1, label: UNLABELED, length: 0.01727189033414576, volume: 0.001026756054840853,
  height: 0.9722222222222222}
- {id: 2, label: ARM_B, length: 0.18132394026287021, volume: 0.11095005133780275,
  height: 0.7981981981981981}
- {id: 3, label: LEG_B, length: 0.21519217124655127, volume: 0.23989853234281575,
  height: 0.25072463768115943}
- {id: 4, label: LOWBODY, length: 0.06585697061447487, volume: 0.16941474904874074,
  height: 0.5833333333333334}
- {id: 5, label: BODY, length: 0.016068145874770255, volume: 0.020716313341788972,
  height: 0.6833333333333333}
- {id: 6, label: LEG_A, length: 0.22869240007116756, volume: 0.24080449356767533,
  height: 0.2254901960784313}
- {id: 7, label: HEAD, length: 0.09060760669549688, volume: 0.12665337923536873, height: 0.7999999999999999}
- {id: 8, label: ARM_A, length: 0.16115519148207855, volume: 0.0891465845261823, height: 0.6473118279569892}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
