id: syn-3999
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.26277744836113215, volume: 0.2502037489812551, height: 0.26950152207001526}
- {id: 1, label: BODY, length: 0.09410894358342103, volume: 0.2052431404509644, height: 0.684779299847793}
- {id: 2, label: ARM_A, length: 0.16556474432604779, volume: 0.09453952730236348,
  height: 0.7191780821917809}
- {id: 3, label: LEG_B, length: 0.22873969679788458, volume: 0.23444716109752783,
  height: 0.39089161259312666}
- {id: 4, label: HEAD, length: 0.09116299131877999, volume: 0.12116272751969573, height: 0.8968321917808217}
- {id: 5, label: ARM_B, length: 0.1576461756127344, volume: 0.09440369464819343, height: 0.7833904109589042}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
