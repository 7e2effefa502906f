id: syn-4406
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2070
nodes:
- {id: 0, label: LEG_B, length: 0.23569733615128033, volume: 0.2306149732620321, height: 0.25650188604327967}
- {id: 1, label: LEG_A, length: 0.23800861777644042, volume: 0.2466577540106952, height: 0.2695015220700152}
- {id: 2, label: LOWBODY, length: 0.07660509053581321, volume: 0.20240641711229948,
  height: 0.6775114155251142}
- {id: 3, label: ARM_A, length: 0.1750253654528337, volume: 0.0966577540106952, height: 0.8299758259468172}
- {id: 4, label: ARM_B, length: 0.15037106066500133, volume: 0.08997326203208557,
  height: 0.7085779517286366}
- {id: 5, label: BODY, length: 0.014552894785725348, volume: 0.015641711229946526,
  height: 0.7960426179604261}
- {id: 6, label: HEAD, length: 0.06774721840974215, volume: 0.11524064171122995, height: 0.9103065883887802}
- {id: 7, label: UNLABELED, length: 0.041992416223163645, volume: 0.002807486631016043,
  height: 0.5136986301369864}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
