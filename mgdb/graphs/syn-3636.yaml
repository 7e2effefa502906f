id: syn-3636
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.22924501161859226, volume: 0.09618685630210888,
  height: 0.7900843881856539}
- {id: 1, label: BODY, length: 0.020718160588506375, volume: 0.016490926924963217,
  height: 0.7784810126582278}
- {id: 2, label: HEAD, length: 0.10931196501132055, volume: 0.1298430603236881, height: 0.9043600562587903}
- {id: 3, label: BODY_LEGS, length: 0.36432236791718703, volume: 0.6458435507601765,
  height: 0.3563777994157741}
- {id: 4, label: ARM_A, length: 0.2038705506931518, volume: 0.10660863168219716, height: 0.8565400843881854}
- {id: 5, label: UNLABELED, length: 0.03072841434263127, volume: 0.0013487003433055417,
  height: 0.8658227848101266}
- {id: 6, label: UNLABELED, length: 0.04180352982861071, volume: 0.0036782736635605686,
  height: 0.8623417721518986}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
