id: syn-3792
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1260
nodes:
- {id: 0, label: LEG_A, length: 0.23353823536354434, volume: 0.19018954918032785,
  height: 0.25050505050505056}
- {id: 1, label: ARM_A, length: 0.14266362264479127, volume: 0.09836065573770492,
  height: 0.7783333333333333}
- {id: 2, label: HEAD, length: 0.08770001224126589, volume: 0.11039959016393443, height: 0.9038461538461539}
- {id: 3, label: BODY_LEGS, length: 0.15044442595014668, volume: 0.3441342213114754,
  height: 0.67}
- {id: 4, label: LEG_B, length: 0.20787810266274254, volume: 0.16752049180327866,
  height: 0.2833333333333334}
- {id: 5, label: ARM_B, length: 0.1777756011375093, volume: 0.08939549180327869, height: 0.7717948717948718}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
