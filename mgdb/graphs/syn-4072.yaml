id: syn-4072
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2430
nodes:
- {id: 0, label: BODY_LEGS, length: 0.15590986950201807, volume: 0.3463458338666326,
  height: 0.6262577085361896}
- {id: 1, label: LEG_B, length: 0.21514252826201277, volume: 0.1487264815051837, height: 0.2330938533470179}
- {id: 2, label: LEG_A, length: 0.2307725426646396, volume: 0.14808652246256243, height: 0.21724548306826788}
- {id: 3, label: ARM_B, length: 0.16473391823966763, volume: 0.11237680788429542,
  height: 0.6722423146473778}
- {id: 4, label: UNLABELED, length: 0.0158868567454608, volume: 0.008831434788173557,
  height: 0.7974683544303797}
- {id: 5, label: HEAD, length: 0.08602054228883861, volume: 0.1396390630999616, height: 0.9050632911392404}
- {id: 6, label: ARM_A, length: 0.1315337422973625, volume: 0.09599385639319084, height: 0.6924050632911392}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
