id: syn-3434
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1746171973323678, volume: 0.11077773855747736, height: 0.6768893756845564}
- {id: 1, label: LEG_B, length: 0.23476678466740197, volume: 0.24461701376632547,
  height: 0.39796394881853}
- {id: 2, label: BODY, length: 0.08663531268234605, volume: 0.1745499470525944, height: 0.6628868414835816}
- {id: 3, label: HEAD, length: 0.09300480060389005, volume: 0.14084009883515708, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.16856476431437434, volume: 0.10989528179785857,
  height: 0.6797512631169839}
- {id: 5, label: LEG_A, length: 0.24241114039961975, volume: 0.21931991999058711,
  height: 0.26056224899598396}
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
