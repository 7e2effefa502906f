id: syn-3901
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1800
nodes:
- {id: 0, label: LEG_A, length: 0.2136937717315979, volume: 0.13531440700451047, height: 0.14969879518072288}
- {id: 1, label: LEG_B, length: 0.15979867990949334, volume: 0.10798620323693288,
  height: 0.1927710843373494}
- {id: 2, label: LEG_A, length: 0.020759872832987213, volume: 0.010480233483682674,
  height: 0.00240963855421687}
- {id: 3, label: BODY_LEGS, length: 0.1718507176791003, volume: 0.4357919872645264,
  height: 0.5542168674698795}
- {id: 4, label: ARM_B, length: 0.16096534768533027, volume: 0.08835234810294508,
  height: 0.8570281124497992}
- {id: 5, label: BODY, length: 0.01216085195242315, volume: 0.012204828867073494,
  height: 0.746987951807229}
- {id: 6, label: HEAD, length: 0.08325398553565586, volume: 0.11315998938710534, height: 0.8493975903614458}
- {id: 7, label: ARM_A, length: 0.17751677267341207, volume: 0.09671000265322367,
  height: 0.846762048192771}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
