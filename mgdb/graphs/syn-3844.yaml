id: syn-3844
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_A, length: 0.18944976729384766, volume: 0.10184821077467558,
  height: 0.7146776406035665}
- {id: 1, label: HEAD_UPARM, length: 0.09434828839479316, volume: 0.14064752916502818,
  height: 0.919973544973545}
- {id: 2, label: BODY_ARM, length: 0.1152068493999476, volume: 0.2672696290470573,
  height: 0.7080610021786492}
- {id: 3, label: LEG_A, length: 0.30434418247946227, volume: 0.24839428496526414,
  height: 0.27274557165861496}
- {id: 4, label: LEG_B, length: 0.2966509124319493, volume: 0.24184034604797483, height: 0.2815843621399176}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
