id: syn-4440
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 90
nodes:
- {id: 0, label: LOWARM_A, length: 0.06256717118177213, volume: 0.01205567984091474,
  height: 0.6029411764705882}
- {id: 1, label: ARM_A, length: 0.0875828724646428, volume: 0.0924683072334079, height: 0.7760180995475112}
- {id: 2, label: UNLABELED, length: 0.013487331709285585, volume: 0.002858563261247825,
  height: 0.6911764705882352}
- {id: 3, label: LOWBODY, length: 0.06494710709813555, volume: 0.04325130499627144,
  height: 0.6349673202614379}
- {id: 4, label: BODY, length: 0.059409181338747376, volume: 0.039895600298284865,
  height: 0.6676470588235294}
- {id: 5, label: LEG_B, length: 0.2586958656625832, volume: 0.18655232413621675, height: 0.2749331550802138}
- {id: 6, label: HEAD_UPARMS_BODY, length: 0.10524223108171127, volume: 0.19823514789957744,
  height: 0.8897058823529411}
- {id: 7, label: BODY_ARM, length: 0.08267320343495978, volume: 0.15809097688292317,
  height: 0.7040106951871657}
- {id: 8, label: LEG_A, length: 0.26539503602816233, volume: 0.26659209545115586,
  height: 0.29680851063829766}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
