id: syn-4530
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 555
nodes:
- {id: 0, label: UNLABELED, length: 0.028470538088314692, volume: 0.0011569953720185118,
  height: 0.5323383084577116}
- {id: 1, label: ARM_B, length: 0.19824308663747348, volume: 0.11000355998576004,
  height: 0.7210613598673302}
- {id: 2, label: HEAD, length: 0.0769852450629334, volume: 0.11828052687789249, height: 0.9174958540630183}
- {id: 3, label: BODY_LEGS, length: 0.19404971534393128, volume: 0.49448202207191166,
  height: 0.537313432835821}
- {id: 4, label: LEG_B, length: 0.14922337608138456, volume: 0.08072267710929155,
  height: 0.13757300454250485}
- {id: 5, label: BODY, length: 0.024048129028043583, volume: 0.03542185831256675,
  height: 0.8009950248756219}
- {id: 6, label: LEG_A, length: 0.13626698896219336, volume: 0.07769668921324314,
  height: 0.1832504145936982}
- {id: 7, label: ARM_A, length: 0.1927129207957257, volume: 0.08223567105731576, height: 0.8034023431230946}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
