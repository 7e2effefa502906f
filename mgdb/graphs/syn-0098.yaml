id: syn-0098
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18537912061971035, volume: 0.12538267003859976,
  height: 0.9087073264288454}
- {id: 1, label: LEG_B, length: 0.24063813388872984, volume: 0.23865300146412885,
  height: 0.25652286230948074}
- {id: 2, label: BODY, length: 0.08377455091871401, volume: 0.21536004259283908, height: 0.6652601969057665}
- {id: 3, label: HEAD, length: 0.06767967387397758, volume: 0.07626780247570876, height: 0.8788426763110307}
- {id: 4, label: LEG_A, length: 0.23714940007915786, volume: 0.2282709969386397, height: 0.25652286230948074}
- {id: 5, label: ARM_A, length: 0.18537912061971037, volume: 0.11606548649008386,
  height: 0.9087073264288454}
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
