id: syn-4372
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_A, length: 0.16095216659013806, volume: 0.09773839439227613,
  height: 0.6891891891891893}
- {id: 1, label: BODY, length: 0.08194441027575407, volume: 0.21610898029361195, height: 0.6697635135135135}
- {id: 2, label: HEAD, length: 0.09666378797180099, volume: 0.1194286470043645, height: 0.897804054054054}
- {id: 3, label: ARM_B, length: 0.17251761812326014, volume: 0.09628356037561168,
  height: 0.8938223938223937}
- {id: 4, label: LEG_A, length: 0.24804918674631768, volume: 0.23898955164660757,
  height: 0.27117117117117107}
- {id: 5, label: LEG_B, length: 0.23987283029272918, volume: 0.2314508662875281, height: 0.2652761457109282}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
