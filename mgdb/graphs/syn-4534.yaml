id: syn-4534
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.2072712337536213, volume: 0.14503488071656193, height: 0.23986342296201454}
- {id: 1, label: ARM_B, length: 0.18574814593516478, volume: 0.12591508052708641,
  height: 0.7328638497652582}
- {id: 2, label: BODY_LEGS, length: 0.1390859637365929, volume: 0.350271294462148,
  height: 0.6126760563380282}
- {id: 3, label: BODY, length: 0.030946572919780476, volume: 0.02911032641460684,
  height: 0.7953051643192488}
- {id: 4, label: LEG_A, length: 0.20097535620705614, volume: 0.1427956248385152, height: 0.21247484909456746}
- {id: 5, label: ARM_A, length: 0.16475593778024852, volume: 0.0783739557316338, height: 0.6600591201530169}
- {id: 6, label: HEAD, length: 0.07121678966753593, volume: 0.12849883730944797, height: 0.9147706753340556}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
