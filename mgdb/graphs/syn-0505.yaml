id: syn-0505
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.28715826363033425, volume: 0.09795870483341156,
  height: 0.14565826330532214}
- {id: 1, label: FULL, length: 0.45572386849657415, volume: 0.8137024870952605, height: 0.679454390451833}
- {id: 2, label: LEG_B, length: 0.2571178678730916, volume: 0.08833880807132802, height: 0.1773231031543052}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
