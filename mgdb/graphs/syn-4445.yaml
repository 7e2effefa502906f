id: syn-4445
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2970
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2970
nodes:
- {id: 0, label: ARM_B, length: 0.15603696401668982, volume: 0.09318268376285388,
  height: 0.795042735042735}
- {id: 1, label: LEG_B, length: 0.21819278348008592, volume: 0.1518344547416529, height: 0.21926364234056536}
- {id: 2, label: BODY_LEGS, length: 0.14067040172570322, volume: 0.3912657102957979,
  height: 0.6346153846153846}
- {id: 3, label: LEG_A, length: 0.22796367125044037, volume: 0.1542465405611273, height: 0.22638326585695007}
- {id: 4, label: UNLABELED, length: 0.01719293182952456, volume: 0.007871016884600736,
  height: 0.821937321937322}
- {id: 5, label: HEAD, length: 0.07242561840915918, volume: 0.10054589310651263, height: 0.9224194608809991}
- {id: 6, label: ARM_A, length: 0.16751762928839695, volume: 0.10105370064745461,
  height: 0.787087912087912}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
