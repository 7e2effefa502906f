id: syn-2580
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1554020775172639, volume: 0.0998234133167134, height: 0.6873883928571429}
- {id: 1, label: LEG_B, length: 0.2538595463159183, volume: 0.25366157681520723, height: 0.25946180555555554}
- {id: 2, label: HEAD, length: 0.09350906391666178, volume: 0.13472525189570997, height: 0.8928819444444445}
- {id: 3, label: BODY, length: 0.09149380256906185, volume: 0.20110106990755167, height: 0.6563078703703704}
- {id: 4, label: ARM_A, length: 0.16721327775733555, volume: 0.08787784356497351,
  height: 0.6817887931034485}
- {id: 5, label: LEG_A, length: 0.2385222319237586, volume: 0.22281084449984417, height: 0.24644097222222225}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
