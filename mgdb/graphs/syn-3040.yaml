id: syn-3040
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.175023250578699, volume: 0.09621258399511301, height: 0.8424657534246573}
- {id: 1, label: LEG_B, length: 0.22903897694445943, volume: 0.2556505803298717, height: 0.26311516996448503}
- {id: 2, label: BODY, length: 0.07468047095342052, volume: 0.18578191814294437, height: 0.6578028471662638}
- {id: 3, label: HEAD, length: 0.14057760312130727, volume: 0.1264508246792914, height: 0.9323126510878322}
- {id: 4, label: ARM_A, length: 0.1746785346246831, volume: 0.09857971899816738, height: 0.8424657534246573}
- {id: 5, label: LEG_A, length: 0.20600116377743075, volume: 0.23732437385461208,
  height: 0.2740718681755014}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
