id: syn-4426
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2670
nodes:
- {id: 0, label: UNLABELED, length: 0.027633861807358162, volume: 0.0014502307185234014,
  height: 0.6756756756756757}
- {id: 1, label: ARM_A, length: 0.10405879211088856, volume: 0.1012524719841793, height: 0.7291997880233175}
- {id: 2, label: HEAD, length: 0.07842369970502004, volume: 0.14634146341463414, height: 0.9048048048048049}
- {id: 3, label: ARM_B, length: 0.18587466966516125, volume: 0.0971654581410679, height: 0.8983671171171171}
- {id: 4, label: BODY, length: 0.0853908291732794, volume: 0.17824653922214898, height: 0.6956644144144144}
- {id: 5, label: LEG_A, length: 0.2629021537800359, volume: 0.24284772577455507, height: 0.28106231231231227}
- {id: 6, label: LEG_B, length: 0.25571599375825654, volume: 0.23269611074489124,
  height: 0.26726726726726724}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
