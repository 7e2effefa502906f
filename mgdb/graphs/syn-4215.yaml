id: syn-4215
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_A, length: 0.13692527239849317, volume: 0.10460251046025104,
  height: 0.6486928104575164}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.1750032732598527, volume: 0.32585266894890325,
  height: 0.8611111111111113}
- {id: 2, label: BODY, length: 0.07407166538429519, volume: 0.11157601115760112, height: 0.6671296296296296}
- {id: 3, label: LEG_A, length: 0.3262507885826631, volume: 0.2396348421453024, height: 0.2987163299663299}
- {id: 4, label: LEG_B, length: 0.28774900037469586, volume: 0.21833396728794216,
  height: 0.3793724279835391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
