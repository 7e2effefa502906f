id: syn-4396
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1770
nodes:
- {id: 0, label: LEG_B, length: 0.2655539182044568, volume: 0.23235255310727004, height: 0.2621256038647342}
- {id: 1, label: LEG_A, length: 0.2485087912826169, volume: 0.23591502836785852, height: 0.24434988179669018}
- {id: 2, label: LOWBODY, length: 0.085017830616118, volume: 0.20635967805779123,
  height: 0.6594444444444445}
- {id: 3, label: ARM_B, length: 0.1274406613807321, volume: 0.08932576857105157, height: 0.6914285714285716}
- {id: 4, label: BODY, length: 0.018948503151900123, volume: 0.015305449267713416,
  height: 0.7799999999999999}
- {id: 5, label: HEAD, length: 0.0887621912876704, volume: 0.12547829528961602, height: 0.8999999999999999}
- {id: 6, label: ARM_A, length: 0.16576810407650563, volume: 0.09526322733869902,
  height: 0.7076543209876545}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
