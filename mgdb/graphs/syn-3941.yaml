id: syn-3941
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3000
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3000
nodes:
- {id: 0, label: LEG_B, length: 0.20005270077204626, volume: 0.12393483709273183,
  height: 0.2916221033868094}
- {id: 1, label: BODY_LEGS, length: 0.1541353629775429, volume: 0.3986215538847118,
  height: 0.8002424242424243}
- {id: 2, label: LEG_A, length: 0.20503166713274656, volume: 0.14636591478696742,
  height: 0.30246212121212124}
- {id: 3, label: BODY, length: 0.01481918698665584, volume: 0.014912280701754387,
  height: 0.9575757575757577}
- {id: 4, label: ARM_A, length: 0.1764524072738375, volume: 0.10288220551378446, height: 0.8228956228956228}
- {id: 5, label: ARM_B, length: 0.1700102986161886, volume: 0.0918546365914787, height: 0.8255892255892255}
- {id: 6, label: HEAD, length: 0.0794983762409823, volume: 0.12142857142857143, height: 0.9909090909090909}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
