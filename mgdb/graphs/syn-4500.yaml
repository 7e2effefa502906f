id: syn-4500
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2715
nodes:
- {id: 0, label: LEG_A, length: 0.05883047995942154, volume: 0.024720762155059136,
  height: 0.0801169590643275}
- {id: 1, label: LEG_B, length: 0.14258876715470192, volume: 0.10997043363994743,
  height: 0.3945119208277103}
- {id: 2, label: LEG_B, length: 0.15953278823272618, volume: 0.11366622864651775,
  height: 0.3459289248762933}
- {id: 3, label: BODY_LEGS, length: 0.1220406735199021, volume: 0.3279402102496715,
  height: 0.7694235588972429}
- {id: 4, label: LEG_A, length: 0.026269290882274157, volume: 0.02899145860709593,
  height: 0.5929824561403508}
- {id: 5, label: LEG_A, length: 0.03872097232079021, volume: 0.01913600525624179,
  height: 0.5087719298245614}
- {id: 6, label: BODY, length: 0.024947252136341795, volume: 0.029402102496714853,
  height: 0.8947368421052633}
- {id: 7, label: ARM_A, length: 0.16747951923118204, volume: 0.12155059132720106,
  height: 0.7810526315789473}
- {id: 8, label: ARM_B, length: 0.14271203609851674, volume: 0.08771353482260184,
  height: 0.7836257309941519}
- {id: 9, label: HEAD, length: 0.09102386863067481, volume: 0.13633377135348226, height: 0.9418859649122807}
- {id: 10, label: UNLABELED, length: 0.02585435183346834, volume: 0.0005749014454664914,
  height: 0.6505847953216375}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
- [8, 10]
