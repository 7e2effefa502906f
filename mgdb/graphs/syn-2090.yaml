id: syn-2090
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: BODY, length: 0.08318347934292582, volume: 0.19300968004138036, height: 0.6639254385964913}
- {id: 1, label: LEG_B, length: 0.25209928860185726, volume: 0.21067021355205795,
  height: 0.2764177886576906}
- {id: 2, label: ARM_B, length: 0.13546533931833873, volume: 0.11815561959654178,
  height: 0.7177033492822966}
- {id: 3, label: UNLABELED, length: 0.012567385228696094, volume: 0.006502623217320624,
  height: 0.7763157894736842}
- {id: 4, label: HEAD, length: 0.08679947860386414, volume: 0.13389492352028376, height: 0.894736842105263}
- {id: 5, label: LEG_A, length: 0.259429537471727, volume: 0.2453262395625508, height: 0.26717058603956695}
- {id: 6, label: ARM_A, length: 0.170455491432591, volume: 0.09244070050986478, height: 0.6719298245614034}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 6]
