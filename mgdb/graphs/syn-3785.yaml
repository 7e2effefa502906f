id: syn-3785
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_B, length: 0.2240695022697648, volume: 0.11891480730223124, height: 0.1773504273504274}
- {id: 1, label: BODY_LEGS, length: 0.17926190924592011, volume: 0.36574543610547666,
  height: 0.5771441202475683}
- {id: 2, label: ARM_B, length: 0.10715267555811776, volume: 0.07771298174442191,
  height: 0.672676282051282}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12206742253499689, volume: 0.19523326572008115,
  height: 0.8842780026990552}
- {id: 4, label: LEG_A, length: 0.2208356467010435, volume: 0.12981744421906694, height: 0.1766381766381767}
- {id: 5, label: ARM_A, length: 0.14661284369015695, volume: 0.11257606490872211,
  height: 0.6708333333333333}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
