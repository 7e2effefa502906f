id: syn-2166
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.18988868738591194, volume: 0.10828937452901281,
  height: 0.7384126984126983}
- {id: 1, label: UNLABELED, length: 0.03260401728839808, volume: 0.0024114544084400903,
  height: 0.5533333333333333}
- {id: 2, label: UNLABELED, length: 0.02557571174224581, volume: 0.0007535795026375283,
  height: 0.56}
- {id: 3, label: LOWARM_A, length: 0.08650575108714494, volume: 0.17430293896006027,
  height: 0.6672592592592593}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.12219767183532737, volume: 0.21974378296910324,
  height: 0.8923976608187134}
- {id: 5, label: LEG_B, length: 0.28834423857015595, volume: 0.24830444611906557,
  height: 0.27472222222222226}
- {id: 6, label: LEG_A, length: 0.254883922090816, volume: 0.24619442351168047, height: 0.3459459459459458}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
