id: syn-3545
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l+arms_raised+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
  left_arm_pose: arms_raised
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021361792480685725, volume: 0.001388050694025347,
  height: 0.6193548387096774}
- {id: 1, label: UNLABELED, length: 0.01592878168367903, volume: 0.0008449004224502112,
  height: 0.6263440860215053}
- {id: 2, label: ARM_B, length: 0.1886576209861898, volume: 0.11231140615570308, height: 0.6898188511091738}
- {id: 3, label: LEG_B, length: 0.21828431212768343, volume: 0.24013277006638506,
  height: 0.24263674614305755}
- {id: 4, label: LOWBODY, length: 0.06949123062553703, volume: 0.17429088714544358,
  height: 0.5649641577060932}
- {id: 5, label: BODY, length: 0.019331077302864798, volume: 0.027459263729631866,
  height: 0.671146953405018}
- {id: 6, label: LEG_A, length: 0.23516111257693356, volume: 0.23886541943270972,
  height: 0.2182163187855787}
- {id: 7, label: HEAD, length: 0.08684680607388132, volume: 0.12251056125528065, height: 0.7795698924731183}
- {id: 8, label: ARM_A, length: 0.1449372661425455, volume: 0.08219674109837055, height: 0.8440860215053765}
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
