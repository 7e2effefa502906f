id: syn-3897
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1770
nodes:
- {id: 0, label: LEG_B, length: 0.24765792948813106, volume: 0.24534962661235574,
  height: 0.24454618906544562}
- {id: 1, label: LEG_A, length: 0.2378283056244979, volume: 0.2287847929395791, height: 0.2545710267229254}
- {id: 2, label: BODY, length: 0.08764175439461368, volume: 0.20773930753564157, height: 0.6273734177215189}
- {id: 3, label: ARM_A, length: 0.16976579678552975, volume: 0.09517990495587238,
  height: 0.8566907775768535}
- {id: 4, label: ARM_B, length: 0.17092362507946407, volume: 0.09355057705363205,
  height: 0.8514767932489451}
- {id: 5, label: HEAD, length: 0.08618258862776339, volume: 0.12939579090291922, height: 0.847356664184661}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
