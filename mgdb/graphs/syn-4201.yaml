id: syn-4201
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_A, length: 0.18811363680248433, volume: 0.08961574258742189,
  height: 0.8485347985347989}
- {id: 1, label: BODY, length: 0.11549011190505955, volume: 0.31804281345565755, height: 0.6669453734671128}
- {id: 2, label: HEAD, length: 0.0654199665070716, volume: 0.10783140539821832, height: 0.9098290598290598}
- {id: 3, label: ARM_B, length: 0.202698898025244, volume: 0.09679563887780882, height: 0.7907925407925406}
- {id: 4, label: LEG_A, length: 0.20287636520980729, volume: 0.19997340779151712,
  height: 0.31410256410256404}
- {id: 5, label: LEG_B, length: 0.22540102155033345, volume: 0.18774099188937643,
  height: 0.2628205128205128}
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
