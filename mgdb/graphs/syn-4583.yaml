id: syn-4583
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1455
nodes:
- {id: 0, label: ARM_B, length: 0.1685584525280541, volume: 0.11954199777834744, height: 0.8677884615384615}
- {id: 1, label: BODY_LEGS, length: 0.15772738604335268, volume: 0.4193796462445527,
  height: 0.5499999999999999}
- {id: 2, label: HEAD, length: 0.07484491412807734, volume: 0.11441510723746047, height: 0.8556547619047619}
- {id: 3, label: ARM_A, length: 0.16831361695619826, volume: 0.091685892506195, height: 0.8306891025641024}
- {id: 4, label: LEG_B, length: 0.17531666245821945, volume: 0.12304537298128686,
  height: 0.17689393939393944}
- {id: 5, label: LEG_A, length: 0.1824899356592565, volume: 0.11450055541314194, height: 0.1703125}
- {id: 6, label: BODY, length: 0.017535353544821976, volume: 0.0161497052037939, height: 0.7513888888888888}
- {id: 7, label: UNLABELED, length: 0.03983376867602132, volume: 0.0010253781081773904,
  height: 0.925}
- {id: 8, label: UNLABELED, length: 0.01537991000599834, volume: 0.0002563445270443476,
  height: 0.9375}
edges:
- [0, 1]
- [0, 6]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 6]
- [3, 7]
- [3, 8]
- [4, 5]
- [7, 8]
