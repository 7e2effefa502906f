id: syn-2157
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.05891597691060313, volume: 0.08103182391700547,
  height: 0.7138157894736842}
- {id: 1, label: BODY_ARM, length: 0.08640812684889734, volume: 0.1426468526566662,
  height: 0.6439393939393938}
- {id: 2, label: LEG_B, length: 0.3427515675182443, volume: 0.21295387634936214, height: 0.27097635392829894}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.17222107388175606, volume: 0.32644048787326513,
  height: 0.8552631578947368}
- {id: 4, label: LEG_A, length: 0.33970325484049907, volume: 0.23692695920370113,
  height: 0.27126239511823025}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
