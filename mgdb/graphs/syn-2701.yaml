id: syn-2701
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.30886136845130957, volume: 0.2501064735945486, height: 0.29638028050726467}
- {id: 1, label: ARM_A, length: 0.18498675656129843, volume: 0.09870102214650768,
  height: 0.7707231040564375}
- {id: 2, label: BODY_ARM, length: 0.09445564147911033, volume: 0.22178449744463372,
  height: 0.7032195594287097}
- {id: 3, label: HEAD_UPARM, length: 0.09509275217064415, volume: 0.1708901192504259,
  height: 0.9012345679012346}
- {id: 4, label: LEG_A, length: 0.31660348133763755, volume: 0.25851788756388416,
  height: 0.2816555872111427}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
