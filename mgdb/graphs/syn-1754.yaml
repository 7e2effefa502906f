id: syn-1754
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.1365135446806001, volume: 0.10396869759642258, height: 0.6118326118326118}
- {id: 1, label: LOWARM_A, length: 0.01848331401167797, volume: 0.019564002235885967,
  height: 0.6038961038961038}
- {id: 2, label: LEG_B, length: 0.3180607899335581, volume: 0.2203279299422396, height: 0.2805735930735931}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.20544025028637486, volume: 0.4148500093161915,
  height: 0.8116883116883118}
- {id: 4, label: LEG_A, length: 0.321502101087789, volume: 0.24128936090926026, height: 0.28327922077922074}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
