id: syn-3627
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.21497996070280317, volume: 0.09820770930518045,
  height: 0.7639767932489451}
- {id: 1, label: HEAD, length: 0.1080079789230634, volume: 0.13024797446599556, height: 0.9101514023330851}
- {id: 2, label: BODY_LEGS, length: 0.3795643983664589, volume: 0.654493002700712,
  height: 0.3565076273937033}
- {id: 3, label: UNLABELED, length: 0.018796454172280652, volume: 0.007795236926098698,
  height: 0.7848101265822784}
- {id: 4, label: ARM_A, length: 0.2046214078119214, volume: 0.10422293150012275, height: 0.8594409282700421}
- {id: 5, label: UNLABELED, length: 0.03136298626509632, volume: 0.0013503560029462312,
  height: 0.8658227848101266}
- {id: 6, label: UNLABELED, length: 0.04266681375837614, volume: 0.0036827890989442665,
  height: 0.8623417721518986}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
