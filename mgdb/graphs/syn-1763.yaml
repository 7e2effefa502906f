id: syn-1763
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02636254332640577, volume: 0.002637528259231349,
  height: 0.554954954954955}
- {id: 1, label: ARM_A, length: 0.19125018436762461, volume: 0.10079125847776942,
  height: 0.7517696267696268}
- {id: 2, label: UNLABELED, length: 0.02103316814381957, volume: 0.0005651846269781463,
  height: 0.5619369369369369}
- {id: 3, label: HEAD_UPARM, length: 0.08958850805364525, volume: 0.16098342125094198,
  height: 0.9048048048048049}
- {id: 4, label: LEG_B, length: 0.28185658961653653, volume: 0.24067445365486062,
  height: 0.2780062671367019}
- {id: 5, label: BODY_ARM, length: 0.09861771901170037, volume: 0.2502825923134891,
  height: 0.6956644144144144}
- {id: 6, label: LEG_A, length: 0.2912912874802677, volume: 0.2440655614167295, height: 0.31992706992706993}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
