id: syn-3430
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.026259544232100678, volume: 0.002465512180804226,
  height: 0.5662650602409639}
- {id: 1, label: ARM_B, length: 0.1297400934421258, volume: 0.09779864983856765, height: 0.697973713033954}
- {id: 2, label: UNLABELED, length: 0.015976526381904246, volume: 0.0005283240387437628,
  height: 0.5903614457831325}
- {id: 3, label: LEG_B, length: 0.22939325339997402, volume: 0.2080422659230995, height: 0.39347634440199825}
- {id: 4, label: HEAD, length: 0.09457891372161392, volume: 0.1441737599060757, height: 0.8965863453815262}
- {id: 5, label: LEG_A, length: 0.2668488551331034, volume: 0.2830642794247138, height: 0.2780177313025687}
- {id: 6, label: BODY, length: 0.07386948609220396, volume: 0.14986791899031404, height: 0.6698042168674698}
- {id: 7, label: ARM_A, length: 0.16333332759697386, volume: 0.11405928969768123,
  height: 0.7077274615704197}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
