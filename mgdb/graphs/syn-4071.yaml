id: syn-4071
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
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
- {id: 0, label: BODY_ARM, length: 0.08893134085149412, volume: 0.1823336693548387,
  height: 0.6634050880626222}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11944946716713953, volume: 0.2183719758064516,
  height: 0.8767123287671234}
- {id: 2, label: LOWARM_A, length: 0.08067972787990967, volume: 0.0851814516129032,
  height: 0.550228310502283}
- {id: 3, label: LEG_A, length: 0.2866047079916542, volume: 0.19430443548387094, height: 0.2556039850560398}
- {id: 4, label: ARM_A, length: 0.14867745656547046, volume: 0.10181451612903225,
  height: 0.6461187214611872}
- {id: 5, label: LEG_B, length: 0.24893552396828625, volume: 0.2174899193548387, height: 0.28180039138943247}
- {id: 6, label: UNLABELED, length: 0.026721775576045603, volume: 0.0005040322580645161,
  height: 0.4942922374429224}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
