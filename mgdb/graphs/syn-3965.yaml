id: syn-3965
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3840
nodes:
- {id: 0, label: LEG_B, length: 0.23350826573229438, volume: 0.21813224267211997,
  height: 0.24963924963924955}
- {id: 1, label: BODY, length: 0.0944219532483024, volume: 0.2314928425357873, height: 0.6306818181818181}
- {id: 2, label: LEG_A, length: 0.25993290333111924, volume: 0.2458077709611452, height: 0.2548701298701299}
- {id: 3, label: ARM_B, length: 0.17341936583882034, volume: 0.09256987048398091,
  height: 0.8359307359307359}
- {id: 4, label: ARM_A, length: 0.16447514041036404, volume: 0.09706884798909338,
  height: 0.8511131725417439}
- {id: 5, label: HEAD, length: 0.07424237143909944, volume: 0.1149284253578732, height: 0.8367346938775511}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
