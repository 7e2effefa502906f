id: syn-1534
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.1282266452970631, volume: 0.06717087552877836, height: 0.11217948717948718}
- {id: 1, label: ARM_B, length: 0.20032518683297007, volume: 0.10575567234969875,
  height: 0.4752314814814816}
- {id: 2, label: LEG_A, length: 0.10035066094135346, volume: 0.18292526599153955,
  height: 0.3287037037037036}
- {id: 3, label: HEAD, length: 0.0835822568383015, volume: 0.10960133316241508, height: 0.7417534722222224}
- {id: 4, label: BODY, length: 0.08014054664785536, volume: 0.19587232406101782, height: 0.49435763888888884}
- {id: 5, label: LEG_A, length: 0.2318090488914786, volume: 0.24330214075118575, height: 0.19896640826873382}
- {id: 6, label: ARM_A, length: 0.17556565455097792, volume: 0.0953723881553647, height: 0.7892795138888891}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
