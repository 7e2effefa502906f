id: syn-3792
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1290
nodes:
- {id: 0, label: UNLABELED, length: 0.033353052292303724, volume: 0.009554940910233848,
  height: 0.6923076923076923}
- {id: 1, label: ARM_A, length: 0.06013557107114876, volume: 0.06877042997234098,
  height: 0.7773892773892773}
- {id: 2, label: UNLABELED, length: 0.06875348909881542, volume: 0.007794820216243403,
  height: 0.5833333333333334}
- {id: 3, label: BODY, length: 0.05670104555412889, volume: 0.03306512446567766, height: 0.7384615384615384}
- {id: 4, label: LOWBODY, length: 0.059505323895884636, volume: 0.054312295700276604,
  height: 0.6025641025641024}
- {id: 5, label: LEG_A, length: 0.2435698595947864, volume: 0.1932361076188082, height: 0.28205128205128205}
- {id: 6, label: BODY_ARM, length: 0.10037267256555811, volume: 0.21146592909228068,
  height: 0.6794871794871795}
- {id: 7, label: HEAD_UPARM, length: 0.08918877133263738, volume: 0.16079959768669855,
  height: 0.8910256410256411}
- {id: 8, label: LOWBODY, length: 0.010650304373808638, volume: 0.013578073925069151,
  height: 0.5683760683760684}
- {id: 9, label: LOWBODY, length: 0.014557209003809725, volume: 0.017726929846618056,
  height: 0.5626780626780626}
- {id: 10, label: LEG_B, length: 0.19899411732669506, volume: 0.17286899673120446,
  height: 0.30792330792330785}
- {id: 11, label: LOWARM_A, length: 0.06421858389042312, volume: 0.056826753834548674,
  height: 0.5226495726495727}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [1, 7]
- [2, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
- [9, 10]
- [9, 11]
- [10, 11]
