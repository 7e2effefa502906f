id: syn-3863
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 750
nodes:
- {id: 0, label: LEG_B, length: 0.24535356863745658, volume: 0.24243990695270093,
  height: 0.3488951136009959}
- {id: 1, label: LEG_A, length: 0.23611286288320024, volume: 0.24489532178857584,
  height: 0.3380452956376347}
- {id: 2, label: LOWBODY, length: 0.07685752948009462, volume: 0.1817006978547428,
  height: 0.8338779956427017}
- {id: 3, label: ARM_B, length: 0.17159777013552374, volume: 0.10377358490566037,
  height: 0.7689075630252098}
- {id: 4, label: BODY, length: 0.014808095073386837, volume: 0.010338588782631171,
  height: 0.888888888888889}
- {id: 5, label: HEAD, length: 0.09779209608898173, volume: 0.13478935125355387, height: 0.9446366782006921}
- {id: 6, label: ARM_A, length: 0.15747807770135624, volume: 0.08206254846213491,
  height: 0.7850980392156862}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
