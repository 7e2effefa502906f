id: syn-3909
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2160
nodes:
- {id: 0, label: LEG_A, length: 0.24887281627140895, volume: 0.26193424129866555,
  height: 0.23464798477771998}
- {id: 1, label: LEG_B, length: 0.23979187396179544, volume: 0.23111844820470492,
  height: 0.24054436196535864}
- {id: 2, label: LOWBODY, length: 0.08107395464244639, volume: 0.21227128903563078,
  height: 0.6097560975609756}
- {id: 3, label: ARM_A, length: 0.1512423213840044, volume: 0.07648920071536662, height: 0.8282926829268293}
- {id: 4, label: BODY, length: 0.016117890090164178, volume: 0.017196313110469118,
  height: 0.7181571815718157}
- {id: 5, label: HEAD, length: 0.07826034264123134, volume: 0.11060668592653736, height: 0.823170731707317}
- {id: 6, label: ARM_B, length: 0.1846408010089493, volume: 0.09038382170862568, height: 0.832840601133284}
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
