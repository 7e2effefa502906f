id: syn-2258
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18284286930340843, volume: 0.10979613651981371,
  height: 0.6052917723812977}
- {id: 1, label: BODY, length: 0.06914206034088259, volume: 0.15774604871344583, height: 0.5674157303370785}
- {id: 2, label: UNLABELED, length: 0.011827110680197811, volume: 0.00511567534549897,
  height: 0.6516853932584269}
- {id: 3, label: HEAD, length: 0.09086985006431199, volume: 0.12476139573948233, height: 0.7528089887640449}
- {id: 4, label: ARM_A, length: 0.17845274657646018, volume: 0.11063602351683592,
  height: 0.8314606741573032}
- {id: 5, label: LEG_B, length: 0.23597630388218738, volume: 0.24120027487210813,
  height: 0.34036722389695806}
- {id: 6, label: LEG_A, length: 0.23088905915255167, volume: 0.25074444529281514,
  height: 0.23174157303370785}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
