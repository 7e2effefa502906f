id: syn-4064
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2190
nodes:
- {id: 0, label: UNLABELED, length: 0.025177087556453235, volume: 0.0010270894851713956,
  height: 0.9842995169082125}
- {id: 1, label: ARM_B, length: 0.18324667807558373, volume: 0.10386442418795737,
  height: 0.8122605363984675}
- {id: 2, label: LEG_B, length: 0.19418524031140333, volume: 0.17576068814995505,
  height: 0.24330259112867814}
- {id: 3, label: BODY_LEGS, length: 0.1295696168557268, volume: 0.33264860700988574,
  height: 0.5164690382081686}
- {id: 4, label: HEAD, length: 0.0911048825503347, volume: 0.11631788419566054, height: 0.8107416879795396}
- {id: 5, label: LEG_A, length: 0.211563070028451, volume: 0.18449094877391192, height: 0.2275754014884449}
- {id: 6, label: ARM_A, length: 0.16515342462204724, volume: 0.08589035819745795,
  height: 0.8136645962732918}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
