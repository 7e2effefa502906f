id: syn-3874
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 990
nodes:
- {id: 0, label: UNLABELED, length: 0.033715284174497755, volume: 0.005404725992961287,
  height: 0.14930555555555552}
- {id: 1, label: BODY_LEGS, length: 0.10841370901668809, volume: 0.0849673202614379,
  height: 0.07843137254901959}
- {id: 2, label: LEG_B, length: 0.06333700531302461, volume: 0.037958773252890904,
  height: 0.2507716049382716}
- {id: 3, label: LEG_A, length: 0.06435902105101496, volume: 0.038461538461538464,
  height: 0.24027777777777773}
- {id: 4, label: BODY_LEGS, length: 0.23131308085407803, volume: 0.5189793866264455,
  height: 0.6944058641975307}
- {id: 5, label: ARM_B, length: 0.19015965379966512, volume: 0.0981649069884364, height: 0.7921474358974357}
- {id: 6, label: ARM_A, length: 0.21193092880271164, volume: 0.10382101558572147,
  height: 0.7545833333333332}
- {id: 7, label: HEAD, length: 0.09677131698831978, volume: 0.11224233283056813, height: 0.9604166666666666}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
