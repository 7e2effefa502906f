id: syn-4585
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1815
nodes:
- {id: 0, label: ARM_B, length: 0.1630836012660841, volume: 0.10591635498129888, height: 0.8729468599033815}
- {id: 1, label: BODY_LEGS, length: 0.176117869827494, volume: 0.4082794967698062,
  height: 0.6001532567049808}
- {id: 2, label: HEAD_UPARM, length: 0.0720813725499354, volume: 0.14433866031961917,
  height: 0.8923076923076924}
- {id: 3, label: LEG_B, length: 0.20766279657446188, volume: 0.12614756885413125,
  height: 0.17726984126984124}
- {id: 4, label: LEG_A, length: 0.1920614441717856, volume: 0.13702822169330162, height: 0.20057347670250902}
- {id: 5, label: ARM_A, length: 0.13009915522198862, volume: 0.07505950357021421,
  height: 0.8031746031746033}
- {id: 6, label: UNLABELED, length: 0.027644047151309928, volume: 0.002125127507650459,
  height: 0.9827777777777778}
- {id: 7, label: UNLABELED, length: 0.031249713236940344, volume: 0.0011050663039782387,
  height: 0.9822222222222221}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [6, 7]
