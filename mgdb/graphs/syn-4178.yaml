id: syn-4178
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_A, length: 0.18387766719860738, volume: 0.11828087167070221,
  height: 0.6309896999552173}
- {id: 1, label: LEG_A, length: 0.1566596708496435, volume: 0.09031476997578694, height: 0.1168831168831169}
- {id: 2, label: BODY_LEGS, length: 0.2233817671167294, volume: 0.4900726392251816,
  height: 0.5023923444976075}
- {id: 3, label: BODY, length: 0.025463235610119844, volume: 0.014164648910411625,
  height: 0.7619047619047619}
- {id: 4, label: HEAD, length: 0.09757340057943856, volume: 0.12324455205811141, height: 0.8958492487904253}
- {id: 5, label: LEG_B, length: 0.14198276098831714, volume: 0.07179176755447943,
  height: 0.14285714285714285}
- {id: 6, label: ARM_B, length: 0.17106149765714423, volume: 0.0921307506053269, height: 0.6348708762501866}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
