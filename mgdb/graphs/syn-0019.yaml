id: syn-0019
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: pose
  name: hands_clasped
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
nodes:
- {id: 0, label: ARM_C, length: 0.3144707778873275, volume: 0.1941848390446521, height: 0.7924324324324324}
- {id: 1, label: LEG_B, length: 0.2510904171278262, volume: 0.23690847055333034, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.02393483743844087, volume: 0.020620086040646784,
  height: 0.855855855855856}
- {id: 3, label: LOWBODY, length: 0.07805638460087055, volume: 0.21361815754339117,
  height: 0.6697635135135135}
- {id: 4, label: HEAD, length: 0.04970080587420646, volume: 0.09063937101320277, height: 0.9324324324324326}
- {id: 5, label: LOWBODY, length: 0.03123030517894954, volume: 0.018543242842308263,
  height: 0.8288288288288288}
- {id: 6, label: LEG_A, length: 0.25151647189237886, volume: 0.22548583296246844,
  height: 0.2596319723979298}
edges:
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
