id: syn-4711
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2985
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2985
nodes:
- {id: 0, label: LEG_B, length: 0.19295028305296946, volume: 0.1495447702344254, height: 0.21256454388984508}
- {id: 1, label: BODY_LEGS, length: 0.08238832742749641, volume: 0.2362893397376156,
  height: 0.5602409638554218}
- {id: 2, label: ARM_B, length: 0.16645299009439035, volume: 0.12122732812387983,
  height: 0.8230421686746988}
- {id: 3, label: LEG_A, length: 0.18294777528241302, volume: 0.1536310846655674, height: 0.23525681674064677}
- {id: 4, label: LOWBODY, length: 0.07275204467924355, volume: 0.04337228475159509,
  height: 0.6970740103270223}
- {id: 5, label: UNLABELED, length: 0.01612181525268178, volume: 0.0006452075417592659,
  height: 0.6566265060240963}
- {id: 6, label: BODY, length: 0.04999302985730767, volume: 0.083590221521256, height: 0.7299196787148595}
- {id: 7, label: UNLABELED, length: 0.028918997262541307, volume: 0.0020790020790020787,
  height: 0.6445783132530121}
- {id: 8, label: HEAD, length: 0.07117407964755645, volume: 0.12710588572657538, height: 0.9088855421686748}
- {id: 9, label: ARM_A, length: 0.13630065744339992, volume: 0.08251487561832388,
  height: 0.7763855421686747}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 6]
- [2, 8]
- [2, 9]
- [4, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
