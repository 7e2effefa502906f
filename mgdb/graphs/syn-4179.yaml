id: syn-4179
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 240
nodes:
- {id: 0, label: UNLABELED, length: 0.02771720607240127, volume: 0.0013607293509320998,
  height: 0.7365079365079364}
- {id: 1, label: ARM_B, length: 0.16822425922011505, volume: 0.0915770853177303, height: 0.7794198139025725}
- {id: 2, label: HEAD, length: 0.07648282648793286, volume: 0.11715879711525377, height: 0.8968253968253967}
- {id: 3, label: BODY, length: 0.01203408333341256, volume: 0.013607293509320996,
  height: 0.7777777777777778}
- {id: 4, label: LOWBODY, length: 0.07915637918019983, volume: 0.19839433936590012,
  height: 0.6587301587301587}
- {id: 5, label: ARM_A, length: 0.17887331466593442, volume: 0.08831133487549325,
  height: 0.6376573617952928}
- {id: 6, label: LEG_B, length: 0.22364369604446208, volume: 0.24819703361001497,
  height: 0.3483923483923484}
- {id: 7, label: LEG_A, length: 0.23386823499554196, volume: 0.24139338685535447,
  height: 0.2568172568172568}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
