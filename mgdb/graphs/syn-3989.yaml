id: syn-3989
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4440
nodes:
- {id: 0, label: LEG_B, length: 0.21132033800836672, volume: 0.15181604389861514,
  height: 0.21011111111111114}
- {id: 1, label: BODY_LEGS, length: 0.12785140997522182, volume: 0.3477920041808205,
  height: 0.6336574074074074}
- {id: 2, label: ARM_B, length: 0.15800968924518424, volume: 0.09237000261301283,
  height: 0.693974358974359}
- {id: 3, label: HEAD_UPARM, length: 0.09193751318757803, volume: 0.14868042853409982,
  height: 0.9102083333333333}
- {id: 4, label: ARM_A, length: 0.176155073420894, volume: 0.10060099294486545, height: 0.7477011494252874}
- {id: 5, label: LEG_A, length: 0.206774123557609, volume: 0.15769532270708128, height: 0.22608187134502922}
- {id: 6, label: UNLABELED, length: 0.02795185260514621, volume: 0.0010452051215050955,
  height: 0.6133333333333333}
edges:
- [0, 1]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
