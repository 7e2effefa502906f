id: syn-4398
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1560
nodes:
- {id: 0, label: LEG_B, length: 0.220659351852748, volume: 0.149156777014366, height: 0.2036585365853658}
- {id: 1, label: BODY_LEGS, length: 0.14234679918915016, volume: 0.3696439725171768,
  height: 0.6191964285714285}
- {id: 2, label: ARM_B, length: 0.1485281476735805, volume: 0.11217988757026857, height: 0.7380434782608695}
- {id: 3, label: LEG_A, length: 0.22619990066177317, volume: 0.15465334166146158,
  height: 0.22039473684210525}
- {id: 4, label: HEAD, length: 0.08883381771420222, volume: 0.11255465334166145, height: 0.9054687499999999}
- {id: 5, label: ARM_A, length: 0.1734319829085461, volume: 0.10181136789506559, height: 0.7087962962962963}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
