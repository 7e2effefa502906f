id: syn-4131
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 150
nodes:
- {id: 0, label: HEAD, length: 0.06345158968217667, volume: 0.11468838893198863, height: 0.8688524590163933}
- {id: 1, label: ARM_A, length: 0.18787794324443094, volume: 0.10835272821308507,
  height: 0.9125683060109288}
- {id: 2, label: UNLABELED, length: 0.011018258527829266, volume: 0.009050943884147917,
  height: 0.8032786885245902}
- {id: 3, label: ARM_B, length: 0.18198228256785307, volume: 0.09775019394879753,
  height: 0.7281420765027322}
- {id: 4, label: BODY, length: 0.0867265196388847, volume: 0.1894233255753814, height: 0.7087011349306431}
- {id: 5, label: LEG_A, length: 0.23519865724634126, volume: 0.24321179208688906,
  height: 0.6549925484351715}
- {id: 6, label: LEG_B, length: 0.23374474909248422, volume: 0.23752262735971036,
  height: 0.3114754098360656}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
