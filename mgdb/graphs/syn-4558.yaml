id: syn-4558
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
- {id: 0, label: HEAD_UPARM, length: 0.12808039005824012, volume: 0.23173464813984762,
  height: 0.912280701754386}
- {id: 1, label: ARM_A, length: 0.1867784571858824, volume: 0.11671896010757508, height: 0.6575438596491228}
- {id: 2, label: BODY_ARM, length: 0.06418772098704875, volume: 0.12254594352308382,
  height: 0.7280701754385965}
- {id: 3, label: LEG_A, length: 0.30505974718873907, volume: 0.2662483191393994, height: 0.325}
- {id: 4, label: LEG_B, length: 0.3158936845800896, volume: 0.26275212909009416, height: 0.33333333333333326}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
