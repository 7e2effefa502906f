id: syn-4007
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_B, length: 0.214828852505111, volume: 0.21483847193219507, height: 0.39443108974358965}
- {id: 1, label: BODY, length: 0.09049952099421252, volume: 0.2222085738852721, height: 0.7978303747534518}
- {id: 2, label: LEG_A, length: 0.2476765087189354, volume: 0.22945584080579784, height: 0.34632709632709624}
- {id: 3, label: ARM_B, length: 0.15167528181390533, volume: 0.10097039675715515,
  height: 0.744983277591973}
- {id: 4, label: ARM_A, length: 0.1876702306220652, volume: 0.10490111779879623, height: 0.767094017094017}
- {id: 5, label: HEAD, length: 0.10764960534577052, volume: 0.1276255988207837, height: 0.9266826923076924}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
