id: syn-2680
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19577404254616204, volume: 0.10531144866958916,
  height: 0.682142857142857}
- {id: 1, label: LEG_B, length: 0.22918061275781035, volume: 0.26251401773881133,
  height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.06661278065105562, volume: 0.17096543990213073, height: 0.6025390625}
- {id: 3, label: HEAD, length: 0.07478477191213226, volume: 0.11000101947191356, height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.23787374958667765, volume: 0.24956672443674183,
  height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.195774042546162, volume: 0.10164134978081357, height: 0.682142857142857}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
