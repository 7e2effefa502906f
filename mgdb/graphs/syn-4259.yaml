id: syn-4259
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_B, length: 0.15945768949010874, volume: 0.10553589484327602,
  height: 0.6788003663003663}
- {id: 1, label: HEAD, length: 0.08634424481193168, volume: 0.1108442871587462, height: 0.8970588235294117}
- {id: 2, label: BODY_LEGS, length: 0.14552251428578872, volume: 0.38801820020222444,
  height: 0.6217126890203813}
- {id: 3, label: ARM_A, length: 0.1594097368590221, volume: 0.10149140546006065, height: 0.7448224852071007}
- {id: 4, label: LEG_B, length: 0.21638333062705112, volume: 0.153690596562184, height: 0.22256872256872257}
- {id: 5, label: LEG_A, length: 0.2328824839260976, volume: 0.1404196157735086, height: 0.22464772464772462}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
