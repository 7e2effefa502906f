id: syn-1572
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16867309556128715, volume: 0.09939759036144577,
  height: 0.7718295218295218}
- {id: 1, label: LEG_B, length: 0.25753365187795724, volume: 0.2473808276584599, height: 0.2610695802185163}
- {id: 2, label: BODY, length: 0.08659025038839327, volume: 0.2108433734939759, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.08074858152040149, volume: 0.11694604504976426, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.23996899171681066, volume: 0.22302252488213722,
  height: 0.2828624078624079}
- {id: 5, label: ARM_A, length: 0.16648542893515014, volume: 0.10240963855421686,
  height: 0.7057057057057056}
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
