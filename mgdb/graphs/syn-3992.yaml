id: syn-3992
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.15326623436793482, volume: 0.10214983713355048,
  height: 0.70621162874684}
- {id: 1, label: LOWBODY, length: 0.08920618157742448, volume: 0.21824104234527686,
  height: 0.6977699530516431}
- {id: 2, label: BODY, length: 0.018861819298380277, volume: 0.01706840390879479,
  height: 0.8309859154929577}
- {id: 3, label: HEAD, length: 0.07993892321879906, volume: 0.12039087947882736, height: 0.9346635367762128}
- {id: 4, label: ARM_B, length: 0.17891834779327645, volume: 0.08156351791530946,
  height: 0.830638149886976}
- {id: 5, label: LEG_A, length: 0.2505968696712928, volume: 0.2337459283387622, height: 0.27648499693815054}
- {id: 6, label: LEG_B, length: 0.229211624072892, volume: 0.22684039087947883, height: 0.34507042253521114}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
