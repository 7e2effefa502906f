id: syn-1455
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.20883331894225027, volume: 0.09004373552868537,
  height: 0.6213066999583854}
- {id: 1, label: BODY_LEGS, length: 0.4526072673339934, volume: 0.716233599176743,
  height: 0.31633535004321517}
- {id: 2, label: UNLABELED, length: 0.016716679710085683, volume: 0.006431695394906098,
  height: 0.6853932584269663}
- {id: 3, label: HEAD, length: 0.10363703855357558, volume: 0.10059171597633138, height: 0.7752808988764043}
- {id: 4, label: ARM_A, length: 0.21820569546009516, volume: 0.0866992539233342, height: 0.8430840759395584}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
