id: syn-3774
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 720
nodes:
- {id: 0, label: UNLABELED, length: 0.02835997720358613, volume: 0.0012995451591942821,
  height: 0.7837837837837838}
- {id: 1, label: ARM_B, length: 0.16076214976572684, volume: 0.09629629629629631,
  height: 0.7811144477811145}
- {id: 2, label: LEG_B, length: 0.19256840492568, volume: 0.13021442495126706, height: 0.19189189189189187}
- {id: 3, label: BODY_LEGS, length: 0.1684752184724701, volume: 0.4372969460688759,
  height: 0.6084187635911773}
- {id: 4, label: HEAD, length: 0.07045025923392927, volume: 0.10435347628330086, height: 0.9189189189189189}
- {id: 5, label: BODY, length: 0.01742570357417822, volume: 0.011176088369070827,
  height: 0.8228228228228229}
- {id: 6, label: LEG_A, length: 0.20258037052512878, volume: 0.1285250162443145, height: 0.19211102994886775}
- {id: 7, label: ARM_A, length: 0.15937791629930068, volume: 0.09083820662768032,
  height: 0.7852852852852852}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
