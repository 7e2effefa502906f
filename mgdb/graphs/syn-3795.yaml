id: syn-3795
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1380
nodes:
- {id: 0, label: LOWARM_A, length: 0.07329370947292378, volume: 0.08652779489707876,
  height: 0.6148325358851674}
- {id: 1, label: LEG_A, length: 0.29262698580091007, volume: 0.22679649944533462,
  height: 0.26052631578947366}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.14631963367652917, volume: 0.2992727720941698,
  height: 0.8514254385964912}
- {id: 3, label: LOWBODY, length: 0.019940829564115126, volume: 0.01627018365586096,
  height: 0.600877192982456}
- {id: 4, label: BODY, length: 0.04510016034789483, volume: 0.04314063848144952, height: 0.6644736842105263}
- {id: 5, label: ARM_A, length: 0.07720607091779912, volume: 0.0746949340564526, height: 0.6710526315789476}
- {id: 6, label: LEG_B, length: 0.2818181347312815, volume: 0.20387033156662146, height: 0.26623740201567747}
- {id: 7, label: LOWARM_B, length: 0.0636944754885465, volume: 0.049426845803032166,
  height: 0.5687134502923976}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
