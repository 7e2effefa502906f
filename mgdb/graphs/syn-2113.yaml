id: syn-2113
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2334471521195268, volume: 0.23399673251151049, height: 0.2528928704740574}
- {id: 1, label: LOWBODY, length: 0.07412549878230706, volume: 0.18394474974008615,
  height: 0.6573099415204678}
- {id: 2, label: LEG_A, length: 0.2451463983210077, volume: 0.23822961532749146, height: 0.2589626239511822}
- {id: 3, label: ARM_B, length: 0.17427627756177325, volume: 0.10626763701173325,
  height: 0.7425438596491227}
- {id: 4, label: BODY, length: 0.013086991219786515, volume: 0.014926481508985593,
  height: 0.763157894736842}
- {id: 5, label: HEAD, length: 0.07720292485775068, volume: 0.1301797118669241, height: 0.8881578947368418}
- {id: 6, label: ARM_A, length: 0.1395017612549038, volume: 0.08918758354373979, height: 0.6951754385964912}
- {id: 7, label: UNLABELED, length: 0.01724652445698481, volume: 0.0008911332244170504,
  height: 0.575657894736842}
- {id: 8, label: UNLABELED, length: 0.025966471425959307, volume: 0.002376355265112134,
  height: 0.5504385964912282}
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
- [6, 7]
- [6, 8]
- [7, 8]
