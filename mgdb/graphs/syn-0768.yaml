id: syn-0768
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.22482406146809963, volume: 0.10576486609169314,
  height: 0.8338235294117646}
- {id: 1, label: LEG_B, length: 0.2720297076476119, volume: 0.2544257830231502, height: 0.4138541666666666}
- {id: 2, label: BODY_ARM, length: 0.09074141899769778, volume: 0.20517476168860643,
  height: 0.6244444444444444}
- {id: 3, label: HEAD_UPARM, length: 0.10510465318605748, volume: 0.18247843849296413,
  height: 0.8125}
- {id: 4, label: LEG_A, length: 0.3073001587005332, volume: 0.252156150703586, height: 0.24024822695035447}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
