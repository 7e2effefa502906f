id: syn-4369
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 960
nodes:
- {id: 0, label: ARM_B, length: 0.12685315098918354, volume: 0.12096878642662866,
  height: 0.6214912280701753}
- {id: 1, label: HEAD_UPARM, length: 0.08937296669747903, volume: 0.14790830203341535,
  height: 0.9013157894736841}
- {id: 2, label: ARM_A, length: 0.15097649106675534, volume: 0.07097526227172646,
  height: 0.7686403508771928}
- {id: 3, label: ARM_A, length: 0.04710812015998325, volume: 0.09804429478046883,
  height: 0.7625313283208018}
- {id: 4, label: BODY, length: 0.0615182940901, volume: 0.1117730863877736, height: 0.6455342902711324}
- {id: 5, label: UNLABELED, length: 0.014449710832089019, volume: 0.009325216940810776,
  height: 0.5657894736842105}
- {id: 6, label: LEG_A, length: 0.24886637620877208, volume: 0.20489573889392565,
  height: 0.25391937290033584}
- {id: 7, label: LEG_B, length: 0.26085488995563777, volume: 0.2361093122652506, height: 0.2774356103023516}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
