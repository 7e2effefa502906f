id: syn-4572
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 735
nodes:
- {id: 0, label: UNLABELED, length: 0.04980446999030945, volume: 0.007514808593404651,
  height: 0.10714285714285715}
- {id: 1, label: LEG_A, length: 0.12579833440051133, volume: 0.06533463000618867,
  height: 0.04849624060150378}
- {id: 2, label: BODY, length: 0.0860676041037566, volume: 0.12403854654760851, height: 0.6928571428571428}
- {id: 3, label: BODY_LEGS, length: 0.17494232197015072, volume: 0.3046591813279109,
  height: 0.41428571428571437}
- {id: 4, label: BODY_ARM, length: 0.13380298214534297, volume: 0.12403854654760851,
  height: 0.6518796992481204}
- {id: 5, label: UNLABELED, length: 0.01803107780074893, volume: 0.002829104411634692,
  height: 0.11428571428571428}
- {id: 6, label: LEG_B, length: 0.05268082836127628, volume: 0.027583768013438245,
  height: 0.17857142857142858}
- {id: 7, label: LEG_A, length: 0.05229701079515209, volume: 0.029440367783573514,
  height: 0.1776785714285714}
- {id: 8, label: UNLABELED, length: 0.053449742344791794, volume: 0.007514808593404651,
  height: 0.10982142857142856}
- {id: 9, label: ARM_A, length: 0.1463692626437402, volume: 0.09486340730262577, height: 0.761904761904762}
- {id: 10, label: HEAD_UPARM, length: 0.10675636544421963, volume: 0.21218283087260187,
  height: 0.8928571428571429}
edges:
- [0, 1]
- [0, 5]
- [0, 7]
- [0, 8]
- [1, 5]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 9]
- [2, 10]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
- [9, 10]
