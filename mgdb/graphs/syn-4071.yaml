id: syn-4071
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2400
nodes:
- {id: 0, label: LEG_A, length: 0.11091566492218852, volume: 0.04269521410579345,
  height: 0.14935064935064934}
- {id: 1, label: LEG_B, length: 0.10817814348764801, volume: 0.08564231738035266,
  height: 0.3356421356421355}
- {id: 2, label: UNLABELED, length: 0.04025029200033872, volume: 0.007304785894206549,
  height: 0.2575757575757576}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14134951059304632, volume: 0.2615869017632242,
  height: 0.8831168831168832}
- {id: 4, label: LEG_A, length: 0.06469122217575915, volume: 0.04584382871536524,
  height: 0.33203463203463196}
- {id: 5, label: BODY_LEGS, length: 0.2102057029594916, volume: 0.414735516372796,
  height: 0.5842663084042393}
- {id: 6, label: LEG_B, length: 0.17754056576436295, volume: 0.05944584382871537,
  height: 0.11638361638361641}
- {id: 7, label: ARM_A, length: 0.14686889809716455, volume: 0.08274559193954661,
  height: 0.6428571428571427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
