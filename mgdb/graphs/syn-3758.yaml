id: syn-3758
topology: ARM+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 240
nodes:
- {id: 0, label: LOWARM_A, length: 0.10711101692505312, volume: 0.06601248884924175,
  height: 0.5981067125645438}
- {id: 1, label: LEG_B, length: 0.2257568523545085, volume: 0.10386134828596916, height: 0.19289278325422904}
- {id: 2, label: BODY_LEGS, length: 0.11507124568249195, volume: 0.23588632598445264,
  height: 0.4995537706381081}
- {id: 3, label: BODY, length: 0.08647424864154535, volume: 0.16808971581496113, height: 0.6812966150315547}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.12878219122492657, volume: 0.22836752899197144,
  height: 0.8853413654618474}
- {id: 5, label: LEG_A, length: 0.20196249728628393, volume: 0.11087039632980757,
  height: 0.21700595485389834}
- {id: 6, label: ARM_A, length: 0.13484194788519063, volume: 0.08691219574359628,
  height: 0.705559078418939}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
