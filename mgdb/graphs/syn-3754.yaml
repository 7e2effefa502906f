id: syn-3754
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.13636221098048862, volume: 0.09950312141674097,
  height: 0.7551020408163265}
- {id: 1, label: LEG_B, length: 0.20234048939834032, volume: 0.10816664543253918,
  height: 0.1599107962744326}
- {id: 2, label: HEAD, length: 0.10072924589179823, volume: 0.12702255064339407, height: 0.9017857142857142}
- {id: 3, label: BODY_LEGS, length: 0.20400626145685793, volume: 0.451777296470888,
  height: 0.5780573593073592}
- {id: 4, label: ARM_A, length: 0.1642585379094067, volume: 0.10549114536883679, height: 0.7651948051948051}
- {id: 5, label: LEG_A, length: 0.1923032543631082, volume: 0.10803924066760096, height: 0.1599107962744326}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
