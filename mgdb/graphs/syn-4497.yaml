id: syn-4497
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2175
nodes:
- {id: 0, label: UNLABELED, length: 0.0320646708351488, volume: 0.008519516647831,
  height: 0.12745098039215688}
- {id: 1, label: LEG_A, length: 0.08074327846813387, volume: 0.043727723202642794,
  height: 0.06745098039215688}
- {id: 2, label: LEG_B, length: 0.07194943699589333, volume: 0.058419542727984004,
  height: 0.21176470588235294}
- {id: 3, label: BODY_LEGS, length: 0.1846236769330875, volume: 0.45005650699817445,
  height: 0.47094474153297683}
- {id: 4, label: LEG_A, length: 0.0510498589537426, volume: 0.014691819525341215,
  height: 0.07647058823529414}
- {id: 5, label: LEG_B, length: 0.07592259870454578, volume: 0.05363818134399723,
  height: 0.20588235294117646}
- {id: 6, label: LEG_A, length: 0.03464032736968857, volume: 0.01816917325914979,
  height: 0.008403361344537815}
- {id: 7, label: ARM_A, length: 0.16806570646631686, volume: 0.09953925063027037,
  height: 0.7821350762527234}
- {id: 8, label: ARM_B, length: 0.2122914270321161, volume: 0.1295314265843693, height: 0.8174880763116058}
- {id: 9, label: HEAD, length: 0.08864901824132672, volume: 0.12370685908023994, height: 0.7757785467128027}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 7]
- [3, 8]
- [3, 9]
- [4, 5]
- [4, 6]
- [7, 8]
- [7, 9]
- [8, 9]
