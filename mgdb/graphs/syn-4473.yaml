id: syn-4473
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2355
nodes:
- {id: 0, label: ARM_B, length: 0.1116825041860706, volume: 0.09236773633998267, height: 0.6425396825396825}
- {id: 1, label: LEG_B, length: 0.2701856297202495, volume: 0.19314830875975716, height: 0.24590964590964592}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.12392041065602498, volume: 0.24562012142237644,
  height: 0.8714285714285714}
- {id: 3, label: BODY, length: 0.0372053073140654, volume: 0.028447528187337385, height: 0.7063492063492064}
- {id: 4, label: LOWBODY, length: 0.07598127586202974, volume: 0.14934952298352128,
  height: 0.5928571428571427}
- {id: 5, label: ARM_A, length: 0.11639289588983079, volume: 0.10407632263660017,
  height: 0.6705882352941177}
- {id: 6, label: LEG_A, length: 0.2646319763717289, volume: 0.186990459670425, height: 0.24444444444444444}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
