id: syn-1975
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2863691538887778, volume: 0.24830500147391177, height: 0.4536599763872491}
- {id: 1, label: BODY_ARM, length: 0.10720843707789973, volume: 0.2137172054632996,
  height: 0.6883116883116883}
- {id: 2, label: HEAD_UPARM, length: 0.10327437941893013, volume: 0.18325636238577184,
  height: 0.8961038961038961}
- {id: 3, label: LEG_A, length: 0.3279213704624839, volume: 0.2579345583177754, height: 0.2638146167557932}
- {id: 4, label: ARM_A, length: 0.1752266591519085, volume: 0.09678687235924142, height: 0.8265306122448979}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
