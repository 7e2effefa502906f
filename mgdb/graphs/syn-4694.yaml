id: syn-4694
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2445
nodes:
- {id: 0, label: BODY_ARM, length: 0.09469949184395099, volume: 0.20760511882998173,
  height: 0.691358024691358}
- {id: 1, label: LEG_A, length: 0.27955247073853484, volume: 0.24541133455210237,
  height: 0.25679012345679014}
- {id: 2, label: HEAD, length: 0.09869580925048584, volume: 0.14822669104204753, height: 0.9007504236262407}
- {id: 3, label: LEG_B, length: 0.26346218500114627, volume: 0.21901279707495433,
  height: 0.2607709750566894}
- {id: 4, label: UNLABELED, length: 0.015855982696935566, volume: 0.009798903107861062,
  height: 0.5706447187928669}
- {id: 5, label: BODY, length: 0.06746967943332363, volume: 0.06018281535648995, height: 0.6378600823045268}
- {id: 6, label: ARM_A, length: 0.08710663740155482, volume: 0.0960146252285192, height: 0.7533803644914757}
- {id: 7, label: LOWARM_A, length: 0.09315774363406813, volume: 0.013747714808043878,
  height: 0.5802469135802469}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
