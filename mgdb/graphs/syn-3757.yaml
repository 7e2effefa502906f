id: syn-3757
topology: ARM*2+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 210
nodes:
- {id: 0, label: UNLABELED, length: 0.03293879064166354, volume: 0.0015298317185109636,
  height: 0.4646153846153846}
- {id: 1, label: ARM_B, length: 0.1274570600392035, volume: 0.07496175420703721, height: 0.6133603238866396}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.13335908930485574, volume: 0.20397756246812848,
  height: 0.8713675213675213}
- {id: 3, label: LEG_B, length: 0.2099912155022564, volume: 0.16267210606833246, height: 0.22307692307692306}
- {id: 4, label: BODY_LEGS, length: 0.13020325238438066, volume: 0.2872259051504334,
  height: 0.5782051282051283}
- {id: 5, label: LEG_A, length: 0.2044954848990718, volume: 0.15795512493625702, height: 0.22871794871794868}
- {id: 6, label: ARM_A, length: 0.1615551072285683, volume: 0.11167771545130034, height: 0.6498327759197323}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
