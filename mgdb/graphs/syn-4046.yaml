id: syn-4046
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1650
nodes:
- {id: 0, label: ARM_B, length: 0.17575628571746715, volume: 0.11371955067524928,
  height: 0.772249589490969}
- {id: 1, label: LEG_B, length: 0.21570509653911304, volume: 0.17884639656695697,
  height: 0.23611111111111113}
- {id: 2, label: BODY, length: 0.027700625399194326, volume: 0.03660229710968068,
  height: 0.700952380952381}
- {id: 3, label: HEAD, length: 0.07627554755714643, volume: 0.10412722453616054, height: 0.8282051282051283}
- {id: 4, label: BODY_LEGS, length: 0.11873343304448862, volume: 0.3303041777104632,
  height: 0.5108225108225108}
- {id: 5, label: LEG_A, length: 0.21813312981123634, volume: 0.1710210778745425, height: 0.23308270676691728}
- {id: 6, label: ARM_A, length: 0.16769588193135415, volume: 0.06537927552694688,
  height: 0.8382594417077174}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
