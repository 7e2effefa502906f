id: syn-4429
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2760
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2760
nodes:
- {id: 0, label: BODY, length: 0.09163220782191313, volume: 0.21572794899043568, height: 0.662210338680927}
- {id: 1, label: ARM_B, length: 0.16196509751928276, volume: 0.08581296493092454,
  height: 0.7342472342472341}
- {id: 2, label: ARM_A, length: 0.17157186935211977, volume: 0.10255047821466524,
  height: 0.687152133580705}
- {id: 3, label: HEAD, length: 0.09128874509763107, volume: 0.12353878852284803, height: 0.8892496392496391}
- {id: 4, label: LEG_B, length: 0.24078383139530996, volume: 0.2246280552603613, height: 0.2666273120818574}
- {id: 5, label: LEG_A, length: 0.24275824881374333, volume: 0.24774176408076512,
  height: 0.26093764391636726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [4, 5]
