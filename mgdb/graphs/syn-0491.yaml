id: syn-0491
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 0
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.17596823338196788, volume: 0.16012508087125296,
  height: 0.7448574100046752}
- {id: 1, label: LEG_B, length: 0.20528396698239848, volume: 0.18718999353029978,
  height: 0.31928243195475436}
- {id: 2, label: HEAD, length: 0.08302690091418438, volume: 0.12303213284451153, height: 0.9140786749482401}
- {id: 3, label: LOWBODY, length: 0.06998831395773007, volume: 0.12691395298684494,
  height: 0.717693236714976}
- {id: 4, label: LEG_A, length: 0.212010112350514, volume: 0.21943066637912445, height: 0.30539452495974234}
- {id: 5, label: LOWBODY, length: 0.026493326932773373, volume: 0.023290920854000433,
  height: 0.8289855072463768}
- {id: 6, label: LOWARM_A, length: 0.12237259335096105, volume: 0.0914384300194091,
  height: 0.7482981993851558}
- {id: 7, label: ARM_A, length: 0.047098456242815126, volume: 0.044640931636834164,
  height: 0.8879227053140097}
- {id: 8, label: BODY, length: 0.057758095886655696, volume: 0.023937890877722665,
  height: 0.8371980676328504}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
