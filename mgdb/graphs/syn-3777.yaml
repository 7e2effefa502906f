id: syn-3777
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 810
nodes:
- {id: 0, label: UNLABELED, length: 0.06533104980165462, volume: 0.009246179529985873,
  height: 0.634090909090909}
- {id: 1, label: ARM_B, length: 0.08866998960450274, volume: 0.0859124181327854, height: 0.758482142857143}
- {id: 2, label: LOWBODY, length: 0.055679771210331915, volume: 0.05586233466033131,
  height: 0.6453125000000001}
- {id: 3, label: LEG_B, length: 0.19939614367087954, volume: 0.12726338769744444,
  height: 0.21226190476190476}
- {id: 4, label: HEAD_UPARM, length: 0.08852121253399757, volume: 0.1487093874406061,
  height: 0.905859375}
- {id: 5, label: BODY_LEGS, length: 0.08854395121730019, volume: 0.20457172210093744,
  height: 0.5182291666666666}
- {id: 6, label: BODY, length: 0.08233912581367618, volume: 0.14601258507769357, height: 0.706640625}
- {id: 7, label: LEG_A, length: 0.1893420978243935, volume: 0.12302555541286758, height: 0.21262626262626266}
- {id: 8, label: ARM_A, length: 0.14217665832326373, volume: 0.09939642994734814,
  height: 0.7355113636363638}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 8]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 8]
