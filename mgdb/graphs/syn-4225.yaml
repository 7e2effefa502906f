id: syn-4225
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.17708047638051597, volume: 0.10657785179017484,
  height: 0.8149350649350648}
- {id: 1, label: LEG_B, length: 0.23747337558907838, volume: 0.2373022481265612, height: 0.2857142857142857}
- {id: 2, label: BODY, length: 0.07796612022788575, volume: 0.18859283930058282, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09474183361715155, volume: 0.12961421038023868, height: 0.8823529411764705}
- {id: 4, label: LEG_A, length: 0.24941475539761607, volume: 0.25353871773522063,
  height: 0.304137722742374}
- {id: 5, label: ARM_A, length: 0.16332343878775224, volume: 0.08437413266722177,
  height: 0.8797498797498798}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
