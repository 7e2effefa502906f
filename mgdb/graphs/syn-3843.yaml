id: syn-3843
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.1548821031309245, volume: 0.09460808786819767, height: 0.7057894736842105}
- {id: 1, label: BODY_UPARM, length: 0.08513287654437696, volume: 0.16362955566650023,
  height: 0.736842105263158}
- {id: 2, label: HEAD_UPARM, length: 0.10182579403522102, volume: 0.1749875187219171,
  height: 0.9078947368421053}
- {id: 3, label: LEG_B, length: 0.24179683785371872, volume: 0.13030454318522214,
  height: 0.18788525367472741}
- {id: 4, label: LEG_A, length: 0.2162526111186363, volume: 0.12169246130803792, height: 0.23019241652518393}
- {id: 5, label: BODY_LEGS, length: 0.11666322788506892, volume: 0.23652021967049422,
  height: 0.5455653021442494}
- {id: 6, label: LOWARM_A, length: 0.08344654943205361, volume: 0.07825761357963053,
  height: 0.6376518218623483}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
