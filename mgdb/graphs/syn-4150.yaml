id: syn-4150
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_B, length: 0.23338983998352467, volume: 0.23389877258309197,
  height: 0.2612612612612612}
- {id: 1, label: ARM_B, length: 0.1615991445524448, volume: 0.09198731209488345, height: 0.7661290322580645}
- {id: 2, label: BODY, length: 0.08599748822853305, volume: 0.21721141911460487, height: 0.6214891361950186}
- {id: 3, label: LEG_A, length: 0.22851160521440506, volume: 0.2492070059302165, height: 0.2443157443157443}
- {id: 4, label: HEAD, length: 0.09071072850764805, volume: 0.11915597848572611, height: 0.8509538950715422}
- {id: 5, label: ARM_A, length: 0.1724125463796349, volume: 0.08743621569438698, height: 0.817131647776809}
- {id: 6, label: UNLABELED, length: 0.027378647133809584, volume: 0.0011032960970900566,
  height: 0.9837837837837837}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
