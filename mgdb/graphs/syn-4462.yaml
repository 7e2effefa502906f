id: syn-4462
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.19471207183790407, volume: 0.09039916514479521,
  height: 0.7683035714285715}
- {id: 1, label: HEAD, length: 0.08412170387813873, volume: 0.10409600834855205, height: 0.9061224489795918}
- {id: 2, label: BODY_LEGS, length: 0.15297701425046675, volume: 0.38507696321419255,
  height: 0.6148571428571429}
- {id: 3, label: LEG_B, length: 0.20105952765189986, volume: 0.17140620923558572,
  height: 0.22187500000000002}
- {id: 4, label: ARM_A, length: 0.1715367088410274, volume: 0.09522567179754761, height: 0.7896551724137932}
- {id: 5, label: LEG_A, length: 0.1955929735405633, volume: 0.1537959822593269, height: 0.21515151515151515}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
