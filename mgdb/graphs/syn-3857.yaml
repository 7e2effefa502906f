id: syn-3857
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_B, length: 0.25137602195563086, volume: 0.21948000527913422,
  height: 0.278445883441258}
- {id: 1, label: LOWBODY, length: 0.08378972326307348, volume: 0.21288108750164972,
  height: 0.6945373467112598}
- {id: 2, label: LEG_A, length: 0.19463888734887572, volume: 0.21961198363468393,
  height: 0.45063405797101447}
- {id: 3, label: BODY, length: 0.028080896492402876, volume: 0.04130922528705293,
  height: 0.7971014492753624}
- {id: 4, label: ARM_A, length: 0.19727311922806276, volume: 0.11072984030618978,
  height: 0.7297802711547453}
- {id: 5, label: ARM_B, length: 0.15359847294224988, volume: 0.08631384452949716,
  height: 0.7216183574879228}
- {id: 6, label: HEAD, length: 0.09124287876970463, volume: 0.10967401346179227, height: 0.9053140096618355}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
