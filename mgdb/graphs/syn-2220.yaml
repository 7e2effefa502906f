id: syn-2220
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.020522167342999734, volume: 0.0014392849026588898,
  height: 0.9802631578947367}
- {id: 1, label: UNLABELED, length: 0.014362963343322058, volume: 0.0009090220437845619,
  height: 0.950657894736842}
- {id: 2, label: ARM_B, length: 0.18272841386284677, volume: 0.1098401636239679, height: 0.7934609250398722}
- {id: 3, label: LEG_B, length: 0.20899444614215232, volume: 0.23392167260056057,
  height: 0.24378654970760233}
- {id: 4, label: BODY, length: 0.080480279132144, volume: 0.1773350503749716, height: 0.5468749999999999}
- {id: 5, label: HEAD, length: 0.0916480284753992, volume: 0.12983864858722824, height: 0.7821637426900585}
- {id: 6, label: LEG_A, length: 0.22191692553474812, volume: 0.23263389137186577,
  height: 0.237781954887218}
- {id: 7, label: ARM_A, length: 0.1793467761663876, volume: 0.1140822664949625, height: 0.624122807017544}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
