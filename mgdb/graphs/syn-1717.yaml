id: syn-1717
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.182885283988162, volume: 0.105664695784856, height: 0.7957351290684627}
- {id: 1, label: LEG_B, length: 0.2509521614246118, volume: 0.2408926187297349, height: 0.2737268518518519}
- {id: 2, label: BODY, length: 0.08328358140932728, volume: 0.19397291626931143, height: 0.6950617283950618}
- {id: 3, label: ARM_A, length: 0.03961517283997111, volume: 0.05655159259965668,
  height: 0.8465608465608465}
- {id: 4, label: LEG_A, length: 0.2434457816497041, volume: 0.24842647339309556, height: 0.29259259259259257}
- {id: 5, label: HEAD, length: 0.048447968145653456, volume: 0.09851230211710851,
  height: 0.9444444444444445}
- {id: 6, label: ARM_B, length: 0.15137005054257024, volume: 0.05597940110623688,
  height: 0.8492063492063493}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
