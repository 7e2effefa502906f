id: syn-3764
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_B, length: 0.24754979800035257, volume: 0.18154501064229375,
  height: 0.27952999381570814}
- {id: 1, label: LOWARM_A, length: 0.05968582805209834, volume: 0.06986352823337924,
  height: 0.5800865800865801}
- {id: 2, label: ARM_B, length: 0.053118048565246, volume: 0.06548140728684113, height: 0.7012987012987012}
- {id: 3, label: HEAD_UPARM, length: 0.09501404292081317, volume: 0.18004256917490924,
  height: 0.8958492487904253}
- {id: 4, label: BODY, length: 0.034246832666512954, volume: 0.0565919619381495, height: 0.7481962481962482}
- {id: 5, label: LOWBODY, length: 0.06735125047251701, volume: 0.11468636534368348,
  height: 0.6417748917748919}
- {id: 6, label: LEG_A, length: 0.2723607028478601, volume: 0.23300363090021284, height: 0.29085497835497837}
- {id: 7, label: ARM_A, length: 0.17067349647459973, volume: 0.09878552648053086,
  height: 0.672759339426006}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
