id: syn-3894
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.16149233599620985, volume: 0.11092480330194762,
  height: 0.7458119658119657}
- {id: 1, label: LEG_B, length: 0.24684612218160493, volume: 0.1680639752353927, height: 0.2275641025641025}
- {id: 2, label: LOWBODY, length: 0.1344548273223969, volume: 0.2860828066554882,
  height: 0.6346153846153845}
- {id: 3, label: BODY, length: 0.020595872547992722, volume: 0.023732748613439957,
  height: 0.7895299145299145}
- {id: 4, label: HEAD_UPARM, length: 0.09842271214330302, volume: 0.14639494389268667,
  height: 0.9096866096866094}
- {id: 5, label: LEG_A, length: 0.22663843259786248, volume: 0.1790274732361666, height: 0.30031080031080026}
- {id: 6, label: ARM_A, length: 0.11154969721062998, volume: 0.0857732490648781, height: 0.6882591093117411}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
