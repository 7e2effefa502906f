id: syn-4715
topology: BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 285
nodes:
- {id: 0, label: BODY_ARM, length: 0.13817850579913976, volume: 0.12282069454287739,
  height: 0.6739618406285074}
- {id: 1, label: LEG_B, length: 0.17656403462462317, volume: 0.09652728561304039,
  height: 0.1495671917127855}
- {id: 2, label: HEAD_UPARM, length: 0.1149813301200243, volume: 0.21254429482636428,
  height: 0.888888888888889}
- {id: 3, label: BODY, length: 0.05063856413038328, volume: 0.036002834868887314,
  height: 0.7345679012345678}
- {id: 4, label: BODY_LEGS, length: 0.18285264854033564, volume: 0.37094259390503187,
  height: 0.5120713305898491}
- {id: 5, label: LEG_A, length: 0.1855787525552502, volume: 0.09163713678242381, height: 0.1544581618655692}
- {id: 6, label: LOWARM_A, length: 0.12068112011983227, volume: 0.06846208362863218,
  height: 0.6341780376868097}
- {id: 7, label: UNLABELED, length: 0.030525044110411265, volume: 0.0010630758327427356,
  height: 0.5209876543209877}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
