id: syn-4154
topology: ARM*2+ARM_C+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_C, length: 0.07674839025110089, volume: 0.08248987854251012,
  height: 0.6777635510029877}
- {id: 1, label: ARM_A, length: 0.13016025538626513, volume: 0.07679655870445344,
  height: 0.7966031483015742}
- {id: 2, label: BODY, length: 0.04922215093904252, volume: 0.02960526315789474, height: 0.75}
- {id: 3, label: HEAD_UPARM, length: 0.10919926968930116, volume: 0.14688765182186234,
  height: 0.9027288732394366}
- {id: 4, label: ARM_B, length: 0.04816928740694697, volume: 0.0931174089068826, height: 0.7273082942097027}
- {id: 5, label: LOWBODY, length: 0.05169382267978159, volume: 0.09843117408906883,
  height: 0.6261737089201878}
- {id: 6, label: LEG_A, length: 0.26044519335111554, volume: 0.23279352226720648,
  height: 0.28884976525821593}
- {id: 7, label: LEG_B, length: 0.2743616302964462, volume: 0.23987854251012147, height: 0.28180464903240576}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
