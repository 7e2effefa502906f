id: syn-2933
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16119504554605044, volume: 0.10458240946045826,
  height: 0.6897119341563784}
- {id: 1, label: LEG_B, length: 0.23617462884983073, volume: 0.216629711751663, height: 0.2718676122931442}
- {id: 2, label: LEG_A, length: 0.25337031342404537, volume: 0.2502586844050259, height: 0.27281529895908985}
- {id: 3, label: BODY, length: 0.08765387919979739, volume: 0.21101256467110127, height: 0.6673164392462639}
- {id: 4, label: HEAD, length: 0.08050409660362287, volume: 0.1206208425720621, height: 0.9005083514887436}
- {id: 5, label: ARM_A, length: 0.1811020363766531, volume: 0.0968957871396896, height: 0.6742112482853224}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
