id: syn-3889
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1530
nodes:
- {id: 0, label: LEG_B, length: 0.3312244924152934, volume: 0.2608582574772432, height: 0.2526851851851852}
- {id: 1, label: BODY, length: 0.05732881186387786, volume: 0.0903771131339402, height: 0.5927777777777777}
- {id: 2, label: LEG_A, length: 0.2952485821870631, volume: 0.2054616384915475, height: 0.24868686868686862}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.20219555876047018, volume: 0.38413524057217174,
  height: 0.82}
- {id: 4, label: ARM_A, length: 0.11400255477329552, volume: 0.05916775032509754,
  height: 0.5866666666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
