id: syn-3750
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16744637938069346, volume: 0.08977846871356394,
  height: 0.0853258321612752}
- {id: 1, label: LEG_B, length: 0.04436723386130831, volume: 0.027982899339292655,
  height: 0.20886075949367086}
- {id: 2, label: ARM_B, length: 0.18883190340618922, volume: 0.09470138618992098,
  height: 0.8540580789277734}
- {id: 3, label: UNLABELED, length: 0.04080871505024042, volume: 0.005052467936261174,
  height: 0.15009041591320071}
- {id: 4, label: BODY, length: 0.01508275359143443, volume: 0.012825495530509134,
  height: 0.7960618846694797}
- {id: 5, label: HEAD, length: 0.08894695463478317, volume: 0.11452260655525327, height: 0.9050632911392404}
- {id: 6, label: BODY_LEGS, length: 0.20844319297370711, volume: 0.5231247570928877,
  height: 0.5128591520996584}
- {id: 7, label: LEG_A, length: 0.0443672338613083, volume: 0.02383728462236041, height: 0.20886075949367086}
- {id: 8, label: ARM_A, length: 0.20170563324033566, volume: 0.10817463401995077,
  height: 0.8434130332864511}
edges:
- [0, 1]
- [0, 3]
- [0, 7]
- [1, 3]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
