id: syn-3998
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_A, length: 0.2576693429551256, volume: 0.24088876845955834, height: 0.2702040816326531}
- {id: 1, label: LOWBODY, length: 0.08106294363205693, volume: 0.19225037257824146,
  height: 0.6739682539682539}
- {id: 2, label: ARM_A, length: 0.17421755341111395, volume: 0.09239940387481371,
  height: 0.6948148148148148}
- {id: 3, label: LEG_B, length: 0.20692719701249937, volume: 0.254979000135483, height: 0.4161616161616161}
- {id: 4, label: BODY, length: 0.01694368704813104, volume: 0.012193469719550199,
  height: 0.7851851851851852}
- {id: 5, label: HEAD, length: 0.0830411476166936, volume: 0.11516054735130743, height: 0.8999999999999999}
- {id: 6, label: ARM_B, length: 0.15615555972096784, volume: 0.09145102289662649,
  height: 0.7850666666666667}
- {id: 7, label: UNLABELED, length: 0.023982568603411775, volume: 0.0006774149844194554,
  height: 0.8522222222222222}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [6, 7]
