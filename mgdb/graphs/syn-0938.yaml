id: syn-0938
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: FULL, length: 0.3754903918471203, volume: 0.7616440987227504, height: 0.698529411764706}
- {id: 1, label: LEG_B, length: 0.2851571199335687, volume: 0.11245558436569673, height: 0.20697167755991286}
- {id: 2, label: LEG_A, length: 0.339352488219311, volume: 0.1259003169115529, height: 0.17555147058823528}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
