id: syn-4567
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 195
nodes:
- {id: 0, label: UNLABELED, length: 0.025339665287524113, volume: 0.0011161672533699667,
  height: 0.4597222222222222}
- {id: 1, label: ARM_A, length: 0.20071719898956236, volume: 0.1306774276637761, height: 0.6963675213675213}
- {id: 2, label: UNLABELED, length: 0.03722863475321809, volume: 0.0026616296041899207,
  height: 0.4644444444444445}
- {id: 3, label: HEAD_UPARM, length: 0.11942759747358837, volume: 0.2164505881342835,
  height: 0.90625}
- {id: 4, label: BODY_ARM, length: 0.10022375476164275, volume: 0.25920837984030226,
  height: 0.6908730158730158}
- {id: 5, label: LEG_A, length: 0.2597671181474985, volume: 0.19584442345668415, height: 0.2756172839506173}
- {id: 6, label: LEG_B, length: 0.2572960305869659, volume: 0.19404138404739418, height: 0.28396825396825404}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
