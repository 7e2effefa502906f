id: syn-3861
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_B, length: 0.23399283719489114, volume: 0.2502968729383824, height: 0.3149717514124294}
- {id: 1, label: LEG_A, length: 0.2586745657666181, volume: 0.24409552711439503, height: 0.29299697805807373}
- {id: 2, label: LOWBODY, length: 0.07388096868593802, volume: 0.17680432774772398,
  height: 0.7375449409347715}
- {id: 3, label: ARM_B, length: 0.15355412288537246, volume: 0.1055548225359546, height: 0.7022128060263654}
- {id: 4, label: BODY, length: 0.02165936111101085, volume: 0.03034701147908695, height: 0.8192090395480226}
- {id: 5, label: ARM_A, length: 0.17906807647677084, volume: 0.07124950521176936,
  height: 0.6783557373855446}
- {id: 6, label: HEAD, length: 0.07917006787939841, volume: 0.12165193297268768, height: 0.9112187247780469}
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
