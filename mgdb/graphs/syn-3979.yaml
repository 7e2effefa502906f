id: syn-3979
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4290
nodes:
- {id: 0, label: LEG_A, length: 0.2611940640163995, volume: 0.2514724711907811, height: 0.2691156462585034}
- {id: 1, label: LOWBODY, length: 0.08240825275356942, volume: 0.16901408450704225,
  height: 0.6666666666666666}
- {id: 2, label: ARM_A, length: 0.14589186038715962, volume: 0.11574903969270167,
  height: 0.6911111111111111}
- {id: 3, label: LEG_B, length: 0.243990375684775, volume: 0.22829705505761844, height: 0.2893939393939395}
- {id: 4, label: BODY, length: 0.012626548210343461, volume: 0.011395646606914212,
  height: 0.7733333333333333}
- {id: 5, label: HEAD, length: 0.09417432256973551, volume: 0.13341869398207426, height: 0.8933333333333334}
- {id: 6, label: ARM_B, length: 0.15971457637801745, volume: 0.09065300896286811,
  height: 0.651358024691358}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
