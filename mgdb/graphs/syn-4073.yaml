id: syn-4073
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2460
nodes:
- {id: 0, label: BODY_LEGS, length: 0.14625394253340512, volume: 0.3539397010387636,
  height: 0.6089743589743589}
- {id: 1, label: LEG_A, length: 0.2320454063368802, volume: 0.15176083101089435, height: 0.22435897435897434}
- {id: 2, label: LEG_B, length: 0.22055771656579498, volume: 0.1542944008107423, height: 0.20841551610782383}
- {id: 3, label: ARM_B, length: 0.16968672671160587, volume: 0.10425639726374461,
  height: 0.683023872679045}
- {id: 4, label: UNLABELED, length: 0.014820162019521252, volume: 0.005827210539650367,
  height: 0.782051282051282}
- {id: 5, label: HEAD, length: 0.09292639361491523, volume: 0.12959209526222448, height: 0.8974358974358974}
- {id: 6, label: ARM_A, length: 0.12370965221787746, volume: 0.10032936407398024,
  height: 0.7102564102564103}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
