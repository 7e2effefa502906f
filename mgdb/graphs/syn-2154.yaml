id: syn-2154
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25415243555272016, volume: 0.2004554187717925, height: 0.26923076923076916}
- {id: 1, label: LEG_A, length: 0.29514971142031987, volume: 0.20287483099694015,
  height: 0.25145687645687637}
- {id: 2, label: BODY_ARM, length: 0.1171088112379849, volume: 0.3089020138048815,
  height: 0.6474358974358972}
- {id: 3, label: HEAD_UPARM, length: 0.12661315119721467, volume: 0.2014516473350886,
  height: 0.8846153846153847}
- {id: 4, label: ARM_A, length: 0.20697589059176041, volume: 0.08631608909129722,
  height: 0.7907361455748552}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
