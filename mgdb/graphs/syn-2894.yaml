id: syn-2894
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.20804711628809058, volume: 0.09567567567567568,
  height: 0.8538908246225317}
- {id: 1, label: LEG_B, length: 0.31829450018032646, volume: 0.25956756756756755,
  height: 0.2706703482129161}
- {id: 2, label: BODY_ARM, length: 0.09142513466469715, volume: 0.20583783783783785,
  height: 0.6890243902439025}
- {id: 3, label: LEG_A, length: 0.27753592545471945, volume: 0.2487567567567568, height: 0.4588306521363084}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10469732341216624, volume: 0.19016216216216217,
  height: 0.896115627822945}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
