id: syn-0025
topology: FULL/c0
provenance:
  kind: synthetic
  unit: pose
  name: full
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
nodes:
- {id: 0, label: FULL, length: 1.0, volume: 1.0, height: 0.47435897435897434}
edges: []
