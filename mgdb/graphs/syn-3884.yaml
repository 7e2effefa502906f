id: syn-3884
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1290
nodes:
- {id: 0, label: BODY, length: 0.10579619526086052, volume: 0.29147165886635473, height: 0.7750455373406193}
- {id: 1, label: LEG_A, length: 0.22715073656381488, volume: 0.18980759230369215,
  height: 0.290983606557377}
- {id: 2, label: LEG_B, length: 0.19645845053461428, volume: 0.18031721268850756,
  height: 0.4389799635701276}
- {id: 3, label: ARM_B, length: 0.19625678389586548, volume: 0.10543421736869475,
  height: 0.82903981264637}
- {id: 4, label: UNLABELED, length: 0.015027313620659148, volume: 0.008190327613104526,
  height: 0.901639344262295}
- {id: 5, label: ARM_A, length: 0.18799884193120597, volume: 0.10179407176287053,
  height: 0.8946845504222553}
- {id: 6, label: HEAD, length: 0.07131167819297979, volume: 0.12298491939677589, height: 0.9800936768149884}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
