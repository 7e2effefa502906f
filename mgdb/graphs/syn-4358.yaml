id: syn-4358
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_A, length: 0.14590752970157025, volume: 0.07592891760904684,
  height: 0.8700444444444444}
- {id: 1, label: LEG_A, length: 0.2460792054913874, volume: 0.23801830910070002, height: 0.2684444444444444}
- {id: 2, label: BODY, length: 0.08052810324272339, volume: 0.22630586968228322, height: 0.6733333333333333}
- {id: 3, label: LEG_B, length: 0.2584194342707898, volume: 0.23774905761981685, height: 0.2567375886524822}
- {id: 4, label: UNLABELED, length: 0.015421446901609487, volume: 0.008885298869143778,
  height: 0.8014814814814816}
- {id: 5, label: HEAD, length: 0.0788341674860601, volume: 0.11402800215401182, height: 0.9126984126984126}
- {id: 6, label: ARM_B, length: 0.1748101129058595, volume: 0.09908454496499729, height: 0.8482758620689653}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
