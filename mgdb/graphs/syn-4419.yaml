id: syn-4419
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2460
nodes:
- {id: 0, label: BODY_ARM, length: 0.12055663306216668, volume: 0.3086544535691724,
  height: 0.6933333333333334}
- {id: 1, label: HEAD, length: 0.08865248523286488, volume: 0.12166771951989892, height: 0.9066666666666666}
- {id: 2, label: LEG_A, length: 0.3086734045794237, volume: 0.23297536323436513, height: 0.2709219858156027}
- {id: 3, label: ARM_A, length: 0.1926392389054601, volume: 0.104358812381554, height: 0.7042857142857143}
- {id: 4, label: LEG_B, length: 0.2894782382200846, volume: 0.23234365129500947, height: 0.268368794326241}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
