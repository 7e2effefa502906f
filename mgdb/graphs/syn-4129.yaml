id: syn-4129
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_A, length: 0.15151674033336843, volume: 0.20226867193474385,
  height: 0.4173850574712644}
- {id: 1, label: LEG_B, length: 0.10947742936494327, volume: 0.03912821820035687,
  height: 0.08716475095785442}
- {id: 2, label: UNLABELED, length: 0.055866582449295286, volume: 0.014657150140198829,
  height: 0.25517241379310346}
- {id: 3, label: BODY, length: 0.07856544717642859, volume: 0.1777976038745858, height: 0.7155172413793104}
- {id: 4, label: ARM_A, length: 0.16862048080592482, volume: 0.09482538873311241,
  height: 0.7161330049261083}
- {id: 5, label: LEG_A, length: 0.21484034503283453, volume: 0.26038745857761925,
  height: 0.3296760710553814}
- {id: 6, label: UNLABELED, length: 0.01596635782327683, volume: 0.0075197552893193995,
  height: 0.8448275862068966}
- {id: 7, label: HEAD, length: 0.06766805694626107, volume: 0.11305123629875097, height: 0.9435736677115988}
- {id: 8, label: ARM_B, length: 0.13747856006766718, volume: 0.09036451695131278,
  height: 0.6551724137931034}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
