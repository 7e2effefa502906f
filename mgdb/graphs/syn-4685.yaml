id: syn-4685
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 825
nodes:
- {id: 0, label: UNLABELED, length: 0.023385327405861106, volume: 0.0007659313725490197,
  height: 0.9887640449438202}
- {id: 1, label: ARM_B, length: 0.17689226249124432, volume: 0.11259191176470588,
  height: 0.8283963227783453}
- {id: 2, label: ARM_A, length: 0.1755256614245353, volume: 0.08363970588235294, height: 0.7405816259087904}
- {id: 3, label: BODY, length: 0.07261807272044914, volume: 0.17708333333333334, height: 0.6125936329588014}
- {id: 4, label: HEAD, length: 0.08211546885229459, volume: 0.12147671568627451, height: 0.8083278255122273}
- {id: 5, label: LEG_A, length: 0.244125224745148, volume: 0.24747242647058823, height: 0.24043475067929787}
- {id: 6, label: LEG_B, length: 0.2253379823604676, volume: 0.25696997549019607, height: 0.23889256076962617}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
