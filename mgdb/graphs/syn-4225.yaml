id: syn-4225
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.18148210746893684, volume: 0.10072595281306715,
  height: 0.76497277676951}
- {id: 1, label: BODY_LEGS, length: 0.13696331167402698, volume: 0.3586984703137153,
  height: 0.6187719298245613}
- {id: 2, label: HEAD, length: 0.0862362651941131, volume: 0.11550427793621987, height: 0.9004934210526315}
- {id: 3, label: LEG_B, length: 0.20037211691043652, volume: 0.155561317085818, height: 0.22393483709273185}
- {id: 4, label: ARM_A, length: 0.19322274702468634, volume: 0.09800362976406535,
  height: 0.7578125}
- {id: 5, label: LEG_A, length: 0.20172345172780023, volume: 0.17150635208711434,
  height: 0.27412280701754377}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
