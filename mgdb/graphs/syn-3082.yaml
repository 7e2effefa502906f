id: syn-3082
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.27820935379869094, volume: 0.2742972758147265, height: 0.2451770451770452}
- {id: 1, label: ARM_A, length: 0.22739556811513287, volume: 0.10427053977888576,
  height: 0.6514328808446456}
- {id: 2, label: BODY_ARM, length: 0.08675030610817812, volume: 0.18440638774477924,
  height: 0.5999999999999999}
- {id: 3, label: LEG_A, length: 0.29651037641772593, volume: 0.26526483127393596,
  height: 0.24452214452214444}
- {id: 4, label: HEAD_UPARM, length: 0.11113439556027216, volume: 0.1717609653876725,
  height: 0.8612685560053981}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
