id: syn-0176
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.2242087880906592, volume: 0.09474616292798112, height: 0.6491228070175438}
- {id: 1, label: LEG_B, length: 0.2854335815027013, volume: 0.25693624557260925, height: 0.2442289935364727}
- {id: 2, label: BODY_ARM, length: 0.107243000000346, volume: 0.24439197166469895,
  height: 0.6052631578947368}
- {id: 3, label: HEAD_UPARM, length: 0.102601772297973, volume: 0.15422077922077923,
  height: 0.868421052631579}
- {id: 4, label: LEG_A, length: 0.28051285810832055, volume: 0.24970484061393156,
  height: 0.24966261808367068}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
