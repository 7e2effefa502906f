id: syn-1408
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.21085565969415304, volume: 0.2423175849465277, height: 0.41565315315315315}
- {id: 1, label: ARM_B, length: 0.17448315687375185, volume: 0.09151211587924732,
  height: 0.8738738738738739}
- {id: 2, label: BODY, length: 0.06756460648028009, volume: 0.19818600243671314, height: 0.703003003003003}
- {id: 3, label: HEAD, length: 0.13812189626264607, volume: 0.11709760389874102, height: 0.949869224062772}
- {id: 4, label: LEG_A, length: 0.2319442004824942, volume: 0.26059293353188034, height: 0.26765765765765764}
- {id: 5, label: ARM_A, length: 0.1770304802066748, volume: 0.09029375930689047, height: 0.8742492492492494}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
