id: syn-1328
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1541639358581575, volume: 0.0971016428476025, height: 0.7349380630630631}
- {id: 1, label: LEG_B, length: 0.23332431994620859, volume: 0.2309336182716709, height: 0.28224566029444076}
- {id: 2, label: BODY, length: 0.09644610945517802, volume: 0.227861626819821, height: 0.662625861155273}
- {id: 3, label: HEAD, length: 0.08569556484974972, volume: 0.10992386803793242, height: 0.8980152027027027}
- {id: 4, label: ARM_A, length: 0.17255141638922947, volume: 0.09790303192199813,
  height: 0.7491554054054055}
- {id: 5, label: LEG_A, length: 0.25781865350147665, volume: 0.23627621210097502,
  height: 0.24765190722637526}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
