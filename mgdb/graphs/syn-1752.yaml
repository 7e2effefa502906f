id: syn-1752
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.11195773563642651, volume: 0.2573515279646358,
  height: 0.6973684210526316}
- {id: 1, label: LEG_B, length: 0.28695642206767974, volume: 0.22708053046319435,
  height: 0.2969497607655503}
- {id: 2, label: HEAD_UPARM, length: 0.09438282089422494, volume: 0.15414184124543534,
  height: 0.9078947368421051}
- {id: 3, label: LEG_A, length: 0.3008519047714584, volume: 0.2652315971554872, height: 0.27765843179377014}
- {id: 4, label: ARM_A, length: 0.20585111663021033, volume: 0.09619450317124736,
  height: 0.8444976076555024}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
