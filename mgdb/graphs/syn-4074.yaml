id: syn-4074
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2490
nodes:
- {id: 0, label: ARM_A, length: 0.11523201307338786, volume: 0.08745148771021992,
  height: 0.6879297173414821}
- {id: 1, label: LEG_A, length: 0.22644846269107588, volume: 0.15562742561448903,
  height: 0.20346320346320343}
- {id: 2, label: HEAD_UPARM, length: 0.10303500213689551, volume: 0.1429495472186287,
  height: 0.9013798701298702}
- {id: 3, label: BODY_LEGS, length: 0.14936899980737608, volume: 0.3495472186287193,
  height: 0.6108225108225107}
- {id: 4, label: ARM_B, length: 0.18348966774516645, volume: 0.11487710219922381,
  height: 0.7071428571428573}
- {id: 5, label: LEG_B, length: 0.22242585454609815, volume: 0.14954721862871928,
  height: 0.2065390749601276}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
