id: syn-3941
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3120
nodes:
- {id: 0, label: LEG_B, length: 0.23214185579174546, volume: 0.2457661021469529, height: 0.4549180327868852}
- {id: 1, label: LEG_A, length: 0.2908155595103692, volume: 0.25990132017602346, height: 0.37016393442622947}
- {id: 2, label: BODY, length: 0.06372700831305739, volume: 0.14988665155354047, height: 0.8287795992714028}
- {id: 3, label: ARM_B, length: 0.14889160414761538, volume: 0.10254700626750234,
  height: 0.8688524590163933}
- {id: 4, label: HEAD, length: 0.09083195713665089, volume: 0.131750900120016, height: 0.978483606557377}
- {id: 5, label: ARM_A, length: 0.1735920151005616, volume: 0.11014801973596479, height: 0.8209331651954602}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
