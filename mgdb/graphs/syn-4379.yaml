id: syn-4379
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 990
nodes:
- {id: 0, label: ARM_A, length: 0.14203638951571418, volume: 0.09618320610687021,
  height: 0.7051458447991193}
- {id: 1, label: HEAD, length: 0.09229836179894889, volume: 0.11577608142493637, height: 0.9044699367088608}
- {id: 2, label: BODY_LEGS, length: 0.15321593082660334, volume: 0.393384223918575,
  height: 0.6144891500904158}
- {id: 3, label: ARM_B, length: 0.166850721114396, volume: 0.10508905852417301, height: 0.7563291139240507}
- {id: 4, label: LEG_A, length: 0.2117696588487717, volume: 0.14885496183206107, height: 0.20577734501785125}
- {id: 5, label: LEG_B, length: 0.2338289378955658, volume: 0.1407124681933842, height: 0.19999999999999998}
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
