id: syn-2640
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18426020192111556, volume: 0.0884174195513146, height: 0.7669285447063225}
- {id: 1, label: BODY_LEGS, length: 0.13331162346364353, volume: 0.3772205867424627,
  height: 0.6234567901234569}
- {id: 2, label: BODY, length: 0.013796982699534392, volume: 0.010455791290224345,
  height: 0.8010973936899864}
- {id: 3, label: HEAD, length: 0.08309630181612601, volume: 0.10638513856461274, height: 0.9074074074074074}
- {id: 4, label: LEG_B, length: 0.21641075870163395, volume: 0.16648056034920314,
  height: 0.20791691162061537}
- {id: 5, label: ARM_A, length: 0.1525992460320181, volume: 0.097858085473556, height: 0.7085810089925317}
- {id: 6, label: LEG_A, length: 0.2165248853659284, volume: 0.15318241802862656, height: 0.20703507740544777}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
