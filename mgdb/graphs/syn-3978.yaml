id: syn-3978
topology: ARM+BODY_ARM+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4260
nodes:
- {id: 0, label: LEG_A, length: 0.2801705438915638, volume: 0.24466718067334875, height: 0.25153016613232276}
- {id: 1, label: BODY_ARM, length: 0.12254523969615733, volume: 0.30287843741968645,
  height: 0.6981494832972842}
- {id: 2, label: LEG_B, length: 0.27398164668388564, volume: 0.1890259573374454, height: 0.25747198007471983}
- {id: 3, label: ARM_A, length: 0.17912678350434424, volume: 0.08609611924955024,
  height: 0.7622188398444105}
- {id: 4, label: LOWARM_A, length: 0.055310468871562754, volume: 0.06232331020303264,
  height: 0.5540334855403348}
- {id: 5, label: HEAD, length: 0.08886531735248614, volume: 0.11500899511693652, height: 0.9171057253249034}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
