id: syn-2955
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16141862761825784, volume: 0.08427052842397165,
  height: 0.8112467306015692}
- {id: 1, label: BODY, length: 0.019307038071469277, volume: 0.029579417655214914,
  height: 0.8164414414414416}
- {id: 2, label: HEAD, length: 0.10704593001100296, volume: 0.12186103836080728, height: 0.9272844272844274}
- {id: 3, label: UNLABELED, length: 0.018526391900360234, volume: 0.0013865352025881992,
  height: 0.7567567567567567}
- {id: 4, label: UNLABELED, length: 0.01749828655257061, volume: 0.0016946541364966877,
  height: 0.7432432432432432}
- {id: 5, label: LEG_B, length: 0.2074619243400675, volume: 0.20898166692343245, height: 0.2837837837837837}
- {id: 6, label: ARM_A, length: 0.16100777172787809, volume: 0.10468340779540902,
  height: 0.808485905260099}
- {id: 7, label: LOWBODY, length: 0.08399334176823801, volume: 0.21075335079340626,
  height: 0.676205617382088}
- {id: 8, label: LEG_A, length: 0.22374068801015537, volume: 0.23678940070867355,
  height: 0.26615746180963573}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
