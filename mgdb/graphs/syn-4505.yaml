id: syn-4505
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3615
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3615
nodes:
- {id: 0, label: ARM_B, length: 0.1898664499713689, volume: 0.11873209169054441, height: 0.8231292517006803}
- {id: 1, label: BODY_LEGS, length: 0.1964634228609411, volume: 0.4546919770773639,
  height: 0.5119047619047619}
- {id: 2, label: LEG_A, length: 0.159601951651544, volume: 0.1034204871060172, height: 0.1904761904761905}
- {id: 3, label: BODY, length: 0.020890964693104235, volume: 0.01952005730659026,
  height: 0.7202380952380952}
- {id: 4, label: HEAD, length: 0.08838361623045539, volume: 0.12123925501432666, height: 0.8214285714285715}
- {id: 5, label: ARM_A, length: 0.1730546998736523, volume: 0.07933381088825216, height: 0.8652380952380953}
- {id: 6, label: LEG_B, length: 0.1717388947189341, volume: 0.10306232091690545, height: 0.15517241379310345}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
