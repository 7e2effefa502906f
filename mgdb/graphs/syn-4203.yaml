id: syn-4203
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 60
nodes:
- {id: 0, label: LEG_B, length: 0.23683114855650478, volume: 0.2424242424242424, height: 0.28510378510378515}
- {id: 1, label: ARM_B, length: 0.17400966820885244, volume: 0.10138248847926265,
  height: 0.8315649867374006}
- {id: 2, label: LOWBODY, length: 0.09532874931771068, volume: 0.20220639575478283,
  height: 0.6089743589743589}
- {id: 3, label: LEG_A, length: 0.23919013577616385, volume: 0.23683843038681743,
  height: 0.23921911421911413}
- {id: 4, label: BODY, length: 0.018675807655387372, volume: 0.01564027370478983,
  height: 0.7243589743589742}
- {id: 5, label: HEAD, length: 0.07783243527215292, volume: 0.11786063398966623, height: 0.8269230769230769}
- {id: 6, label: ARM_A, length: 0.15813205521322787, volume: 0.08364753526043847,
  height: 0.8530571992110452}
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
