id: syn-4337
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:0'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 0
nodes:
- {id: 0, label: ARM_B, length: 0.1945791072656055, volume: 0.10941972417382254, height: 0.8165954415954417}
- {id: 1, label: LEG_B, length: 0.23085798549314648, volume: 0.2503252667187093, height: 0.27697649572649574}
- {id: 2, label: BODY, length: 0.07661568179485977, volume: 0.18501170960187352, height: 0.6738782051282051}
- {id: 3, label: HEAD, length: 0.08118363289274323, volume: 0.1174863387978142, height: 0.896681749622926}
- {id: 4, label: LEG_A, length: 0.24517123583303896, volume: 0.23861566484517302,
  height: 0.2666666666666666}
- {id: 5, label: ARM_A, length: 0.17159235672060608, volume: 0.09914129586260732,
  height: 0.8201121794871794}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
