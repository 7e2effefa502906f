id: syn-3363
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.17199394460009443, volume: 0.17677527151211359,
  height: 0.6965290806754222}
- {id: 1, label: BODY_ARM, length: 0.09621325440215873, volume: 0.2145920356446672,
  height: 0.6890243902439024}
- {id: 2, label: HEAD_UPARM, length: 0.11273896148421196, volume: 0.18835978835978834,
  height: 0.8963414634146342}
- {id: 3, label: LEG_B, length: 0.2898292397317135, volume: 0.17900306321358952, height: 0.27464430894308944}
- {id: 4, label: UNLABELED, length: 0.015690650941774662, volume: 0.005235310498468392,
  height: 0.573170731707317}
- {id: 5, label: LEG_A, length: 0.3135339488400467, volume: 0.23603453077137282, height: 0.28168340506934486}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [4, 5]
