id: syn-4606
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1365
nodes:
- {id: 0, label: LEG_B, length: 0.2745998113052509, volume: 0.2680286629059308, height: 0.3606508875739644}
- {id: 1, label: LEG_A, length: 0.23854675276176482, volume: 0.2346394267418814, height: 0.41913696060037514}
- {id: 2, label: LOWBODY, length: 0.052909985951224786, volume: 0.10824820856837934,
  height: 0.7692307692307692}
- {id: 3, label: BODY, length: 0.03529234178140482, volume: 0.0452812928800122, height: 0.8683760683760683}
- {id: 4, label: ARM_A, length: 0.17431835183248262, volume: 0.1319560908675103, height: 0.7803713527851459}
- {id: 5, label: ARM_B, length: 0.14759547817888125, volume: 0.07989022716877572,
  height: 0.851661918328585}
- {id: 6, label: HEAD, length: 0.07673727818899063, volume: 0.1319560908675103, height: 0.9644688644688645}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
