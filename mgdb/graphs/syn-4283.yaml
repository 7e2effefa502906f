id: syn-4283
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_A, length: 0.050744558320754196, volume: 0.03702789434707479,
  height: 0.23684210526315785}
- {id: 1, label: BODY_LEGS, length: 0.2919944444326132, volume: 0.5317205628239942,
  height: 0.5394736842105263}
- {id: 2, label: ARM_B, length: 0.18670605073568364, volume: 0.10676376203406565,
  height: 0.7053775743707095}
- {id: 3, label: BODY_LEGS, length: 0.1620107666910812, volume: 0.1073808936065169,
  height: 0.1381578947368421}
- {id: 4, label: BODY, length: 0.01750428334295045, volume: 0.017032831399654405,
  height: 0.8157894736842105}
- {id: 5, label: HEAD, length: 0.09199363331927952, volume: 0.11466304616144161, height: 0.9144736842105262}
- {id: 6, label: ARM_A, length: 0.1990462631576377, volume: 0.08541100962725252, height: 0.7183235867446394}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
