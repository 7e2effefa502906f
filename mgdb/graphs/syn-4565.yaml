id: syn-4565
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1095
nodes:
- {id: 0, label: LEG_A, length: 0.29753596135812205, volume: 0.212521030726999, height: 0.2473155929038282}
- {id: 1, label: ARM_A, length: 0.19461543396927036, volume: 0.10661471708137783,
  height: 0.7241176470588235}
- {id: 2, label: BODY_ARM, length: 0.10556861486347228, volume: 0.231205171345081,
  height: 0.6611111111111112}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.1187501877529057, volume: 0.21260958115646858,
  height: 0.8823529411764707}
- {id: 4, label: LEG_B, length: 0.2835298020562295, volume: 0.2370494996900735, height: 0.26822523881347415}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
