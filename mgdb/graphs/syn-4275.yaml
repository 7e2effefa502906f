id: syn-4275
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_B, length: 0.2148295268913323, volume: 0.12919334186939818, height: 0.2096296296296297}
- {id: 1, label: ARM_B, length: 0.17115299272809273, volume: 0.11664532650448142,
  height: 0.7879835390946502}
- {id: 2, label: BODY_LEGS, length: 0.1600043725496678, volume: 0.3973111395646607,
  height: 0.6136625514403292}
- {id: 3, label: LEG_A, length: 0.22831742879493144, volume: 0.1323943661971831, height: 0.20216216216216212}
- {id: 4, label: BODY, length: 0.025710900080541728, volume: 0.02676056338028169,
  height: 0.8211111111111111}
- {id: 5, label: HEAD, length: 0.07351625387545631, volume: 0.1172855313700384, height: 0.9262962962962962}
- {id: 6, label: ARM_A, length: 0.12646852507997766, volume: 0.08040973111395645,
  height: 0.7384444444444443}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
