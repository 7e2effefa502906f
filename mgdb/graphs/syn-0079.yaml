id: syn-0079
topology: ARM*2+BODY+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3021162922697751, volume: 0.25921991197450295, height: 0.2750426257459505}
- {id: 1, label: ARM_B, length: 0.1563066978608703, volume: 0.08893610563059645, height: 0.7962184873949582}
- {id: 2, label: BODY_ARM, length: 0.09950341453310409, volume: 0.23463348004249504,
  height: 0.7052287581699347}
- {id: 3, label: LEG_A, length: 0.2942461177883193, volume: 0.2108058886022158, height: 0.284655722754218}
- {id: 4, label: BODY, length: 0.02042685527478602, volume: 0.015328577932918499,
  height: 0.8308823529411765}
- {id: 5, label: HEAD, length: 0.08393562793138082, volume: 0.11170132038245559, height: 0.9264705882352942}
- {id: 6, label: ARM_A, length: 0.04346499434176442, volume: 0.0793747154348156, height: 0.8253676470588236}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
