id: syn-4517
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.31339239466491003, volume: 0.2176543869015839, height: 0.24186991869918703}
- {id: 1, label: BODY_ARM, length: 0.060890944350712115, volume: 0.11354333511300944,
  height: 0.5694444444444444}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.20780863580203657, volume: 0.36919380672717567,
  height: 0.8124999999999998}
- {id: 3, label: LEG_A, length: 0.3023851774921104, volume: 0.203239010500089, height: 0.2447089947089947}
- {id: 4, label: ARM_A, length: 0.11552284769023094, volume: 0.09636946075814203,
  height: 0.6468253968253969}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
