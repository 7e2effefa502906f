id: syn-4098
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 240
nodes:
- {id: 0, label: LOWARM_B, length: 0.11437345229535423, volume: 0.0907258064516129,
  height: 0.5402597402597403}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2503934943357167, volume: 0.4850569259962049,
  height: 0.791814246359701}
- {id: 2, label: LEG_B, length: 0.19810568438692222, volume: 0.08325426944971537,
  height: 0.15632515632515634}
- {id: 3, label: BODY_LEGS, length: 0.16054302955029293, volume: 0.202561669829222,
  height: 0.4357142857142857}
- {id: 4, label: LEG_A, length: 0.2249767351098136, volume: 0.07246204933586338, height: 0.15784215784215783}
- {id: 5, label: LOWARM_A, length: 0.05160760432190026, volume: 0.0659392789373814,
  height: 0.5827922077922078}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
