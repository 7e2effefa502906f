id: syn-2091
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1661885269609146, volume: 0.09742945782242578, height: 0.6719298245614034}
- {id: 1, label: BODY, length: 0.08110117065340461, volume: 0.19315999409070767, height: 0.6639254385964913}
- {id: 2, label: UNLABELED, length: 0.012252789401820535, volume: 0.008051410843551486,
  height: 0.7763157894736842}
- {id: 3, label: HEAD, length: 0.08462665161982301, volume: 0.12956123504210373, height: 0.894736842105263}
- {id: 4, label: LEG_B, length: 0.2497640554269627, volume: 0.2469345545870882, height: 0.26717058603956695}
- {id: 5, label: ARM_A, length: 0.1638670069920796, volume: 0.11552666568178462, height: 0.6809210526315789}
- {id: 6, label: LEG_A, length: 0.24219979894499502, volume: 0.20933668193233862,
  height: 0.2764177886576906}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
