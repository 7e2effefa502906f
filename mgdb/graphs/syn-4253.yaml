id: syn-4253
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.16036227322762947, volume: 0.10314242270653827,
  height: 0.7297453703703703}
- {id: 1, label: LEG_B, length: 0.23251933134571512, volume: 0.1922199695894577, height: 0.23326210826210816}
- {id: 2, label: BODY, length: 0.12399426305784916, volume: 0.2944754181449569, height: 0.6117149758454108}
- {id: 3, label: HEAD, length: 0.0882341574540018, volume: 0.11860111505321845, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.20796982822905846, volume: 0.1781550937658388, height: 0.22698412698412695}
- {id: 5, label: ARM_A, length: 0.18692014668574583, volume: 0.11340598073998986,
  height: 0.7152777777777778}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
