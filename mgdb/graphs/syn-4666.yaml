id: syn-4666
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_B, length: 0.14663037331675985, volume: 0.10081606124070198,
  height: 0.6469987750102083}
- {id: 1, label: BODY, length: 0.09777028664384997, volume: 0.09373871596735756, height: 0.6610407876230662}
- {id: 2, label: HEAD, length: 0.09100022623939079, volume: 0.1284754820538745, height: 0.885076615589607}
- {id: 3, label: LOWBODY, length: 0.0722847929735444, volume: 0.14587997400158884,
  height: 0.6464135021097046}
- {id: 4, label: ARM_A, length: 0.14497776466948595, volume: 0.09568859680797286,
  height: 0.6824530772588391}
- {id: 5, label: LEG_B, length: 0.22369523702086946, volume: 0.22156423774102696,
  height: 0.2578777269054674}
- {id: 6, label: LEG_A, length: 0.22364131913609958, volume: 0.21383693218747746,
  height: 0.27158931082981724}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
