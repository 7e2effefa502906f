id: syn-0908
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3081093670357096, volume: 0.24234401200247113, height: 0.2781546811397557}
- {id: 1, label: ARM_A, length: 0.17504096261739271, volume: 0.10749271908922425,
  height: 0.7879649372186687}
- {id: 2, label: BODY_ARM, length: 0.10338122051803449, volume: 0.22742917659518136,
  height: 0.702155887230514}
- {id: 3, label: LEG_A, length: 0.3085033321279341, volume: 0.21869208366428386, height: 0.29424307036247344}
- {id: 4, label: HEAD_UPARM, length: 0.10496511770092908, volume: 0.20404200864883948,
  height: 0.9100650593187907}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
