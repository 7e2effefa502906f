id: syn-4160
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 840
nodes:
- {id: 0, label: LEG_A, length: 0.2321225644304474, volume: 0.260823513835562, height: 0.27773406766325726}
- {id: 1, label: ARM_A, length: 0.1806387228310247, volume: 0.10128425791076394, height: 0.8873487903225806}
- {id: 2, label: LEG_B, length: 0.2473383524496948, volume: 0.24480338938170262, height: 0.29110936270653026}
- {id: 3, label: BODY, length: 0.07562660563010655, volume: 0.18072289156626506, height: 0.6941687344913151}
- {id: 4, label: HEAD, length: 0.08664335774217816, volume: 0.11690718919634581, height: 0.9134408602150538}
- {id: 5, label: ARM_B, length: 0.17763039691654842, volume: 0.09545875810936051,
  height: 0.8770772238514175}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
