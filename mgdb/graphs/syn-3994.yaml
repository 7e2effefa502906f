id: syn-3994
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 90
nodes:
- {id: 0, label: UNLABELED, length: 0.0292289489204178, volume: 0.0007774034724021768,
  height: 0.5584415584415585}
- {id: 1, label: ARM_A, length: 0.15372670026128304, volume: 0.11259393625291528,
  height: 0.702922077922078}
- {id: 2, label: HEAD_UPARM, length: 0.08121955691793596, volume: 0.1521119461000259,
  height: 0.9025974025974025}
- {id: 3, label: BODY, length: 0.022659892554387176, volume: 0.023192536926664942,
  height: 0.7857142857142857}
- {id: 4, label: LOWBODY, length: 0.13161956353692703, volume: 0.28465923814459704,
  height: 0.6230001882175795}
- {id: 5, label: LEG_B, length: 0.21989001388361432, volume: 0.15561026172583572,
  height: 0.23046251993620415}
- {id: 6, label: LOWBODY, length: 0.019707169098091875, volume: 0.027856957761078,
  height: 0.7467532467532467}
- {id: 7, label: ARM_B, length: 0.09266536880387555, volume: 0.04923555325213786,
  height: 0.6569900687547746}
- {id: 8, label: LOWBODY, length: 0.025828555128656398, volume: 0.03109613889608707,
  height: 0.7012987012987013}
- {id: 9, label: LEG_A, length: 0.22345423089481076, volume: 0.16286602746825604,
  height: 0.22807017543859645}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 9]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
