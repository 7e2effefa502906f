id: syn-0155
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16826363651623083, volume: 0.0960323886639676, height: 0.8449275362318839}
- {id: 1, label: LEG_B, length: 0.24182037271397414, volume: 0.22315789473684208,
  height: 0.2757158006362672}
- {id: 2, label: HEAD, length: 0.08257479654928226, volume: 0.11627530364372468, height: 0.8975845410628019}
- {id: 3, label: BODY, length: 0.08571296096404928, volume: 0.21327935222672062, height: 0.6676328502415461}
- {id: 4, label: LEG_A, length: 0.25336459674023254, volume: 0.25684210526315787,
  height: 0.2706364209199746}
- {id: 5, label: ARM_A, length: 0.16826363651623083, volume: 0.09441295546558703,
  height: 0.8444444444444442}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
