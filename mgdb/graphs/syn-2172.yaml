id: syn-2172
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26908311877392593, volume: 0.2369212708195759,
  height: 0.8968384502923977}
- {id: 1, label: LOWBODY, length: 0.07434165223926308, volume: 0.18379925159586175,
  height: 0.6776315789473685}
- {id: 2, label: BODY, length: 0.01522862093833339, volume: 0.012987012987012986,
  height: 0.7923976608187134}
- {id: 3, label: LEG_B, length: 0.23862332322284385, volume: 0.23728813559322032,
  height: 0.27827547592385216}
- {id: 4, label: ARM_A, length: 0.1385575246755426, volume: 0.10389610389610389, height: 0.9131944444444444}
- {id: 5, label: LEG_A, length: 0.2641657601500912, volume: 0.2251082251082251, height: 0.278555431131019}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
