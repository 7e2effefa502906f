id: syn-0474
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16433608246070502, volume: 0.10758530754183873,
  height: 0.5789141414141413}
- {id: 1, label: LEG_B, length: 0.3167815422920604, volume: 0.21951749619647903, height: 0.2850378787878787}
- {id: 2, label: LOWARM_A, length: 0.013534700507236841, volume: 0.011953923060204303,
  height: 0.5972222222222222}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.20660332194589312, volume: 0.42501630080417296,
  height: 0.8055555555555556}
- {id: 4, label: LEG_A, length: 0.29874435279410455, volume: 0.2359269723973049, height: 0.2866161616161615}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
