id: syn-4246
topology: ARM_C+BODY+BODY_LEGS+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_C, length: 0.35957183289309114, volume: 0.2144607843137255, height: 0.7548869624341322}
- {id: 1, label: HEAD, length: 0.08273027011440788, volume: 0.11124727668845316, height: 0.9121621621621623}
- {id: 2, label: BODY_LEGS, length: 0.26549846410409106, volume: 0.5633169934640524,
  height: 0.5}
- {id: 3, label: BODY, length: 0.016039670374887904, volume: 0.012391067538126363,
  height: 0.8093093093093092}
- {id: 4, label: LEG_A, length: 0.05606099514685228, volume: 0.02587145969498911,
  height: 0.14864864864864866}
- {id: 5, label: LEG_A, length: 0.13976789633277265, volume: 0.05065359477124183,
  height: 0.037264537264537274}
- {id: 6, label: LEG_B, length: 0.050083449258642616, volume: 0.020152505446623094,
  height: 0.15596846846846846}
- {id: 7, label: UNLABELED, length: 0.03024742177525442, volume: 0.001906318082788671,
  height: 0.09369369369369371}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
