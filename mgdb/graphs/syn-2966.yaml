id: syn-2966
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23628451952464977, volume: 0.22453176643408004,
  height: 0.3056277056277056}
- {id: 1, label: ARM_B, length: 0.15209515607829668, volume: 0.11178846860080793,
  height: 0.6267436267436267}
- {id: 2, label: LOWBODY, length: 0.07168459988844902, volume: 0.1521116415717958,
  height: 0.629251700680272}
- {id: 3, label: LEG_A, length: 0.25742977260881544, volume: 0.22937936099889825,
  height: 0.24413780663780665}
- {id: 4, label: BODY, length: 0.03008002080952792, volume: 0.03327212633125229, height: 0.7467532467532467}
- {id: 5, label: HEAD_UPARM, length: 0.09255125204617835, volume: 0.14315093646713184,
  height: 0.8896103896103896}
- {id: 6, label: ARM_A, length: 0.15987467904408295, volume: 0.10576569959603378,
  height: 0.6656891495601172}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
