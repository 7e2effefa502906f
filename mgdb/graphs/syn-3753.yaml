id: syn-3753
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_B, length: 0.25400889402469273, volume: 0.23626943005181344,
  height: 0.27794840294840284}
- {id: 1, label: ARM_B, length: 0.12433439049009352, volume: 0.11165803108808289,
  height: 0.7226512226512224}
- {id: 2, label: BODY, length: 0.09582589408605895, volume: 0.18471502590673572, height: 0.6697635135135135}
- {id: 3, label: LEG_A, length: 0.287611708831474, volume: 0.23808290155440412, height: 0.2662162162162162}
- {id: 4, label: HEAD, length: 0.09789158274258243, volume: 0.14248704663212436, height: 0.897804054054054}
- {id: 5, label: ARM_A, length: 0.1403275298250983, volume: 0.08678756476683937, height: 0.7381756756756757}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
