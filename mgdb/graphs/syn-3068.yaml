id: syn-3068
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.02684001693779041, volume: 0.002530674846625767,
  height: 0.8531645569620252}
- {id: 1, label: ARM_B, length: 0.20197223590652055, volume: 0.09601226993865032,
  height: 0.8565400843881854}
- {id: 2, label: UNLABELED, length: 0.027999812541613354, volume: 0.0009969325153374234,
  height: 0.8531645569620252}
- {id: 3, label: UNLABELED, length: 0.02165409311183623, volume: 0.0009969325153374234,
  height: 0.8544303797468354}
- {id: 4, label: BODY_LEGS, length: 0.31795647237293134, volume: 0.6778374233128834,
  height: 0.37420886075949356}
- {id: 5, label: HEAD, length: 0.12771777964711878, volume: 0.12062883435582822, height: 0.9174463401210786}
- {id: 6, label: ARM_A, length: 0.20197223590652055, volume: 0.09647239263803682,
  height: 0.8565400843881856}
- {id: 7, label: UNLABELED, length: 0.02349721573837738, volume: 0.0010736196319018406,
  height: 0.8544303797468354}
- {id: 8, label: UNLABELED, length: 0.02799981254161337, volume: 0.001226993865030675,
  height: 0.8556962025316456}
- {id: 9, label: UNLABELED, length: 0.02239032529567804, volume: 0.0022239263803680983,
  height: 0.8575949367088607}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 9]
