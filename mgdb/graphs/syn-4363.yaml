id: syn-4363
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 510
nodes:
- {id: 0, label: UNLABELED, length: 0.02023375391052462, volume: 0.0012017625851248497,
  height: 0.9545454545454545}
- {id: 1, label: UNLABELED, length: 0.02134512491114569, volume: 0.0017358792896247828,
  height: 0.9772727272727272}
- {id: 2, label: ARM_B, length: 0.15111678031597928, volume: 0.09146748564561355,
  height: 0.8273601398601399}
- {id: 3, label: LEG_A, length: 0.21465046725149725, volume: 0.16998264120710374,
  height: 0.1956762749445676}
- {id: 4, label: LEG_B, length: 0.2222342217116426, volume: 0.1822673254106022, height: 0.1915584415584415}
- {id: 5, label: BODY, length: 0.1152138296872449, volume: 0.32340766457470954, height: 0.5511363636363635}
- {id: 6, label: ARM_A, length: 0.16316012005709526, volume: 0.10815863266123646,
  height: 0.7836990595611286}
- {id: 7, label: UNLABELED, length: 0.011731447500521788, volume: 0.006142342101749231,
  height: 0.6931818181818181}
- {id: 8, label: HEAD, length: 0.08031425465434876, volume: 0.11563626652423552, height: 0.7897727272727272}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
