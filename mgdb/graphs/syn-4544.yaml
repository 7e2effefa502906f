id: syn-4544
topology: BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_A, length: 0.1919381616034232, volume: 0.07312982220731297, height: 0.13809523809523808}
- {id: 1, label: BODY_LEGS, length: 0.270618267825518, volume: 0.41437437101643737,
  height: 0.4925396825396826}
- {id: 2, label: LEG_B, length: 0.22267141020721426, volume: 0.07162026165716201,
  height: 0.14036281179138319}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1919142621139476, volume: 0.341580006709158,
  height: 0.8499999999999999}
- {id: 4, label: LOWARM_A, length: 0.12285789824989683, volume: 0.09929553840992954,
  height: 0.6440476190476191}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
