id: syn-1356
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24624286103188356, volume: 0.20704627217466814,
  height: 0.2808441558441559}
- {id: 1, label: ARM_B, length: 0.19718905390469088, volume: 0.12430219575735017,
  height: 0.690672963400236}
- {id: 2, label: LOWBODY, length: 0.0627141336646998, volume: 0.11561840962659718,
  height: 0.7012987012987013}
- {id: 3, label: BODY, length: 0.011982769396262074, volume: 0.011164867882396724,
  height: 0.7922077922077921}
- {id: 4, label: HEAD_UPARM, length: 0.08244312370847817, volume: 0.15730058305421163,
  height: 0.9025974025974025}
- {id: 5, label: LOWBODY, length: 0.016844311309627425, volume: 0.011412976057561095,
  height: 0.606060606060606}
- {id: 6, label: LOWBODY, length: 0.0917081270986793, volume: 0.05483190671132613,
  height: 0.6834415584415585}
- {id: 7, label: LEG_A, length: 0.25285390186347834, volume: 0.2291278997642972, height: 0.2811147186147186}
- {id: 8, label: ARM_A, length: 0.038021718022200446, volume: 0.08919488897159161,
  height: 0.6688311688311689}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
