id: syn-0011
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18062486555589846, volume: 0.10226914591868892,
  height: 0.804242156429518}
- {id: 1, label: LEG_B, length: 0.22275949119092894, volume: 0.24535140245824139,
  height: 0.407626804887079}
- {id: 2, label: BODY, length: 0.0827975933956697, volume: 0.1998109045067759, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.07761583659788594, volume: 0.10983296564765205, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.25513916020611266, volume: 0.24283012921525368,
  height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.18106305305350426, volume: 0.09990545225338796,
  height: 0.804242156429518}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
