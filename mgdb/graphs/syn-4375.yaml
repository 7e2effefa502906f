id: syn-4375
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1140
nodes:
- {id: 0, label: UNLABELED, length: 0.024866285504847697, volume: 0.0006640988179041043,
  height: 0.6114718614718614}
- {id: 1, label: ARM_A, length: 0.15558286551214773, volume: 0.08487182892814452,
  height: 0.7132034632034632}
- {id: 2, label: BODY, length: 0.013939803535907654, volume: 0.013680435648824546,
  height: 0.7777777777777778}
- {id: 3, label: HEAD, length: 0.0794318642806426, volume: 0.11940496745915793, height: 0.8961038961038961}
- {id: 4, label: LEG_A, length: 0.23100649114986332, volume: 0.23482534201089122,
  height: 0.26751279024006286}
- {id: 5, label: LOWBODY, length: 0.07883224921656735, volume: 0.20055784300703947,
  height: 0.6558441558441558}
- {id: 6, label: LEG_B, length: 0.246803011006893, volume: 0.24691194049674595, height: 0.2560425685425685}
- {id: 7, label: ARM_B, length: 0.16953742979313058, volume: 0.09908354363129235,
  height: 0.8829725829725831}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
