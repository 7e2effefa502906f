id: syn-4576
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_B, length: 0.14379835030862895, volume: 0.08843710292249048,
  height: 0.8510709504685411}
- {id: 1, label: HEAD, length: 0.056508579155978324, volume: 0.10046590427784838,
  height: 0.8244979919678714}
- {id: 2, label: BODY, length: 0.027638517086409915, volume: 0.02930961457009742,
  height: 0.7357429718875502}
- {id: 3, label: LEG_B, length: 0.20142096118356473, volume: 0.1468022024565862, height: 0.1934595524956971}
- {id: 4, label: BODY_LEGS, length: 0.15793634049800453, volume: 0.37729775518847947,
  height: 0.5542168674698795}
- {id: 5, label: ARM_A, length: 0.1790014336600474, volume: 0.09563744176196527, height: 0.8205234732031575}
- {id: 6, label: LEG_A, length: 0.19305831770310372, volume: 0.15823803473104617,
  height: 0.21048901488306168}
- {id: 7, label: UNLABELED, length: 0.020101759892075143, volume: 0.002456586192291402,
  height: 0.9819277108433735}
- {id: 8, label: UNLABELED, length: 0.020535740512187265, volume: 0.0013553578991952564,
  height: 0.9578313253012051}
edges:
- [0, 1]
- [0, 2]
- [0, 7]
- [0, 8]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [7, 8]
