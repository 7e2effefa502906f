id: syn-3857
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 570
nodes:
- {id: 0, label: LEG_A, length: 0.21819061524652142, volume: 0.15199892675073787,
  height: 0.24776785714285712}
- {id: 1, label: LEG_B, length: 0.043687248415793745, volume: 0.09109203112422862,
  height: 0.6171875}
- {id: 2, label: LEG_A, length: 0.05087492131575067, volume: 0.1149718272068688, height: 0.6295572916666666}
- {id: 3, label: LEG_B, length: 0.049240365944041874, volume: 0.03219747786423397,
  height: 0.5397135416666666}
- {id: 4, label: BODY, length: 0.06447325216386415, volume: 0.15548698685269655, height: 0.7421875}
- {id: 5, label: LEG_A, length: 0.15848448658665892, volume: 0.12328950898846258,
  height: 0.3528645833333333}
- {id: 6, label: ARM_A, length: 0.17749243161528425, volume: 0.11537429568017174,
  height: 0.7255208333333334}
- {id: 7, label: ARM_B, length: 0.14934592253159043, volume: 0.08451837939361417,
  height: 0.7361778846153846}
- {id: 8, label: HEAD, length: 0.08821075618049447, volume: 0.1310705661389858, height: 0.9062499999999999}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [6, 7]
- [6, 8]
- [7, 8]
