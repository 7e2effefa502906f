id: syn-4077
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2580
nodes:
- {id: 0, label: ARM_A, length: 0.11380090610816873, volume: 0.08536585365853658,
  height: 0.6756756756756757}
- {id: 1, label: BODY, length: 0.025599271826522867, volume: 0.03812580231065468,
  height: 0.8108108108108107}
- {id: 2, label: BODY_LEGS, length: 0.1558873187635468, volume: 0.3568677792041078,
  height: 0.6148648648648648}
- {id: 3, label: HEAD_UPARM, length: 0.08408075559560171, volume: 0.15006418485237483,
  height: 0.9189189189189189}
- {id: 4, label: ARM_B, length: 0.16414598784088763, volume: 0.10847240051347881,
  height: 0.7421171171171171}
- {id: 5, label: LEG_A, length: 0.23279048957884366, volume: 0.13658536585365855,
  height: 0.2048940832724616}
- {id: 6, label: LEG_B, length: 0.22369527028642844, volume: 0.12451861360718869,
  height: 0.21171171171171177}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
