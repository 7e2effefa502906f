id: syn-2583
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2395875700509163, volume: 0.2367450195003689, height: 0.274453256428743}
- {id: 1, label: BODY, length: 0.09443392745454837, volume: 0.20027405923895855, height: 0.6505580923389142}
- {id: 2, label: ARM_B, length: 0.17737516137419027, volume: 0.10277221460946558,
  height: 0.7751956947162426}
- {id: 3, label: LEG_A, length: 0.2540949565383589, volume: 0.24075050068514808, height: 0.2613611654707545}
- {id: 4, label: HEAD, length: 0.09466293786191836, volume: 0.1237482871297565, height: 0.8900080580177274}
- {id: 5, label: ARM_A, length: 0.13984544672006777, volume: 0.0957099188363023, height: 0.6786777843954737}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
