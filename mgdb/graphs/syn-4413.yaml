id: syn-4413
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2010
nodes:
- {id: 0, label: BODY_LEGS, length: 0.06952637502728441, volume: 0.180271677034404,
  height: 0.565114709851552}
- {id: 1, label: LEG_B, length: 0.21391310486396908, volume: 0.1586898565443697, height: 0.21416345742404794}
- {id: 2, label: LOWBODY, length: 0.059739857102919416, volume: 0.11286022597435573,
  height: 0.7171052631578947}
- {id: 3, label: LEG_A, length: 0.21421750991556165, volume: 0.16605306588802846,
  height: 0.21384253316217375}
- {id: 4, label: LOWBODY, length: 0.029306980233801336, volume: 0.03440396089881935,
  height: 0.6293859649122806}
- {id: 5, label: ARM_B, length: 0.07772668935907741, volume: 0.06525326901104483,
  height: 0.8154761904761905}
- {id: 6, label: LOWBODY, length: 0.04915991472941169, volume: 0.040116795734416656,
  height: 0.7790570175438596}
- {id: 7, label: BODY, length: 0.016086681132339024, volume: 0.013710803605433542,
  height: 0.8355263157894737}
- {id: 8, label: HEAD, length: 0.06281586391467568, volume: 0.10600482417163896, height: 0.9276315789473684}
- {id: 9, label: UNLABELED, length: 0.013220299101462314, volume: 0.007236257458423259,
  height: 0.8026315789473684}
- {id: 10, label: ARM_A, length: 0.10995001067637597, volume: 0.0957217214675638,
  height: 0.7243421052631579}
- {id: 11, label: UNLABELED, length: 0.04099641872058329, volume: 0.007871016884600738,
  height: 0.5996240601503758}
- {id: 12, label: LOWARM_A, length: 0.043340295222538815, volume: 0.011806525326901105,
  height: 0.68734335839599}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [2, 9]
- [2, 10]
- [4, 11]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 12]
- [6, 7]
- [6, 9]
- [6, 12]
- [7, 8]
- [7, 9]
- [9, 10]
