id: syn-4177
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.15908261723437964, volume: 0.09553264604810996,
  height: 0.8115384615384617}
- {id: 1, label: HEAD, length: 0.08359179452807691, volume: 0.11257731958762887, height: 0.8990476190476191}
- {id: 2, label: BODY, length: 0.09019515994774933, volume: 0.20632302405498282, height: 0.6717460317460319}
- {id: 3, label: ARM_A, length: 0.1838679011668254, volume: 0.09512027491408935, height: 0.6901477832512317}
- {id: 4, label: LEG_B, length: 0.2399556149642529, volume: 0.2375257731958763, height: 0.3465476190476191}
- {id: 5, label: LEG_A, length: 0.2433069121587158, volume: 0.2529209621993127, height: 0.2657596371882086}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
