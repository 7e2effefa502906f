id: syn-2581
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23325790350415562, volume: 0.2241397343374124, height: 0.31396103896103894}
- {id: 1, label: LOWBODY, length: 0.08754351838462306, volume: 0.19391277063068718,
  height: 0.6433982683982683}
- {id: 2, label: LEG_A, length: 0.25201456155898017, volume: 0.23669072272774813,
  height: 0.266504329004329}
- {id: 3, label: ARM_B, length: 0.16385572356464892, volume: 0.09298190565840393,
  height: 0.6937229437229436}
- {id: 4, label: BODY, length: 0.014262082240198046, volume: 0.015165777638322352,
  height: 0.7647907647907648}
- {id: 5, label: HEAD, length: 0.0981221396678406, volume: 0.13053027925949168, height: 0.8896103896103894}
- {id: 6, label: ARM_A, length: 0.1509440710795534, volume: 0.10657880974793431, height: 0.6731601731601731}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
