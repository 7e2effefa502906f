id: syn-0545
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19694587967366836, volume: 0.1260175167439464, height: 0.5870695256660169}
- {id: 1, label: LEG_B, length: 0.14204799968452753, volume: 0.07903142709943328,
  height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.07875465713318923, volume: 0.14229778464708914,
  height: 0.4108187134502924}
- {id: 3, label: BODY, length: 0.08917214256288114, volume: 0.16682122617207623, height: 0.5895989974937343}
- {id: 4, label: LEG_A, length: 0.24121250951424078, volume: 0.2772797527047913, height: 0.26810616284300504}
- {id: 5, label: HEAD, length: 0.08845440333485469, volume: 0.11798042246264812, height: 0.8754385964912281}
- {id: 6, label: ARM_A, length: 0.16341240809663837, volume: 0.09057187017001544,
  height: 0.6375438596491227}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
