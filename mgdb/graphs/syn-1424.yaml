id: syn-1424
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.21148069384443474, volume: 0.21972566949706074,
  height: 0.46423751686909576}
- {id: 1, label: ARM_B, length: 0.15560370305303167, volume: 0.09875898105813194,
  height: 0.7126068376068375}
- {id: 2, label: BODY, length: 0.08019864605173947, volume: 0.17426518615284126, height: 0.6803418803418803}
- {id: 3, label: LEG_A, length: 0.2850830225157713, volume: 0.2998040496407577, height: 0.2718916303821964}
- {id: 4, label: HEAD, length: 0.09289112957108128, volume: 0.11482691051600259, height: 0.8966817496229261}
- {id: 5, label: ARM_A, length: 0.1747428049639417, volume: 0.09261920313520573, height: 0.7005494505494506}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
