id: syn-4411
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2220
nodes:
- {id: 0, label: LEG_A, length: 0.25752530913933525, volume: 0.22581918673509674,
  height: 0.2815483603154835}
- {id: 1, label: BODY, length: 0.08604517031191358, volume: 0.20015791551519937, height: 0.6852359208523591}
- {id: 2, label: LEG_B, length: 0.2632473976544618, volume: 0.2391104092643769, height: 0.28248235782482345}
- {id: 3, label: ARM_A, length: 0.18221750512467952, volume: 0.08711672588498488,
  height: 0.8970065956367328}
- {id: 4, label: HEAD, length: 0.0875020992987997, volume: 0.14909856560073695, height: 0.9031963470319636}
- {id: 5, label: ARM_B, length: 0.12346251847081027, volume: 0.09869719699960522,
  height: 0.8067772170151406}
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
