id: syn-2161
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25574941303086185, volume: 0.24099909990999097,
  height: 0.27672378620971017}
- {id: 1, label: BODY_ARM, length: 0.07894603490742987, volume: 0.1671917191719172,
  height: 0.6639254385964913}
- {id: 2, label: LEG_A, length: 0.27493040033214544, volume: 0.23364836483648363,
  height: 0.24789839181286552}
- {id: 3, label: ARM_B, length: 0.1828390451866829, volume: 0.10058505850585057, height: 0.6846217105263157}
- {id: 4, label: ARM_A, length: 0.09668019782748846, volume: 0.09203420342034202,
  height: 0.7333333333333335}
- {id: 5, label: HEAD_UPARM, length: 0.11085490871539151, volume: 0.16554155415541552,
  height: 0.8874999999999998}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
