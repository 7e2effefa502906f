id: syn-4090
topology: BODY+BODY_ARM+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 240
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1399382255649179, volume: 0.19046433461969375,
  height: 0.6612505362505362}
- {id: 1, label: HEAD, length: 0.0949598199278816, volume: 0.13083530436947588, height: 0.891295707472178}
- {id: 2, label: BODY, length: 0.09437579972087899, volume: 0.14826341341964397, height: 0.655053490990991}
- {id: 3, label: BODY_ARM, length: 0.18813413546634344, volume: 0.1649446035105191,
  height: 0.7015765765765766}
- {id: 4, label: LEG_B, length: 0.23902691574848448, volume: 0.1856093613842898, height: 0.24013299013299005}
- {id: 5, label: LEG_A, length: 0.24356510357149358, volume: 0.17988298269637745,
  height: 0.25258185014282575}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
