id: syn-1240
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.1844555035401481, volume: 0.1083417640025752, height: 0.8331600831600833}
- {id: 1, label: LOWARM_A, length: 0.08904589612502871, volume: 0.1522119010392716,
  height: 0.668918918918919}
- {id: 2, label: HEAD_UPARM, length: 0.1341976263788067, volume: 0.22523682516324842,
  height: 0.8783783783783784}
- {id: 3, label: LEG_B, length: 0.33276910684052996, volume: 0.2988135749103284, height: 0.29054054054054057}
- {id: 4, label: LEG_A, length: 0.2595318671154866, volume: 0.21539593488457648, height: 0.44777209642074517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
