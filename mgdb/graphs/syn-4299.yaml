id: syn-4299
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 60
nodes:
- {id: 0, label: HEAD, length: 0.07776941161931834, volume: 0.12696282378204268, height: 0.9503367003367001}
- {id: 1, label: ARM_A, length: 0.13585102889275194, volume: 0.07784190041605155,
  height: 0.797739297739298}
- {id: 2, label: BODY, length: 0.02696687733472562, volume: 0.035163065360354316,
  height: 0.8585858585858586}
- {id: 3, label: ARM_B, length: 0.17756561822039865, volume: 0.11823916252851967,
  height: 0.8100649350649349}
- {id: 4, label: BODY_LEGS, length: 0.15237854093621725, volume: 0.3791437390954234,
  height: 0.6666666666666666}
- {id: 5, label: LEG_B, length: 0.2061378963951097, volume: 0.13756542745940142, height: 0.25089126559714797}
- {id: 6, label: LEG_A, length: 0.22333062660147857, volume: 0.12508388135820694,
  height: 0.24415584415584415}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
