id: syn-2618
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02603010566608203, volume: 0.0011986487959028006,
  height: 0.6010416666666666}
- {id: 1, label: ARM_A, length: 0.20934759565404568, volume: 0.13228723983872726,
  height: 0.7584635416666666}
- {id: 2, label: BODY_ARM, length: 0.07944018709533943, volume: 0.16704805491990848,
  height: 0.6806547619047622}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.12239802070478753, volume: 0.21695543205840687,
  height: 0.8812500000000002}
- {id: 4, label: LEG_B, length: 0.2804579622420835, volume: 0.24049253568704368, height: 0.30634057971014494}
- {id: 5, label: LEG_A, length: 0.2823261286376618, volume: 0.2420180887000109, height: 0.2998299319727891}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
