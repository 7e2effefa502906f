id: syn-4677
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_A, length: 0.17800724652313865, volume: 0.1256728629871528, height: 0.6894087069525666}
- {id: 1, label: HEAD_UPARM, length: 0.09750318642397275, volume: 0.1839517691810809,
  height: 0.8944788441692466}
- {id: 2, label: BODY, length: 0.08397399390916632, volume: 0.11368693030933755, height: 0.6914160401002506}
- {id: 3, label: LEG_B, length: 0.23916420572607194, volume: 0.1884734084547477, height: 0.24498746867167914}
- {id: 4, label: LEG_A, length: 0.23377915147980163, volume: 0.19529175339122945,
  height: 0.25096277278562257}
- {id: 5, label: LEG_A, length: 0.04095416839294863, volume: 0.08268140386133639,
  height: 0.5592105263157894}
- {id: 6, label: LOWARM_A, length: 0.12661804754489997, volume: 0.11024187181511519,
  height: 0.613157894736842}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
