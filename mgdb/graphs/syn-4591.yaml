id: syn-4591
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2895
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2895
nodes:
- {id: 0, label: UNLABELED, length: 0.042866848227706075, volume: 0.005426356589147287,
  height: 0.8419047619047618}
- {id: 1, label: LOWARM_A, length: 0.0632915471155304, volume: 0.02463393626184324,
  height: 0.8126666666666665}
- {id: 2, label: ARM_A, length: 0.09308635335331131, volume: 0.07829457364341086,
  height: 0.7906666666666666}
- {id: 3, label: LEG_B, length: 0.20445978220508176, volume: 0.1496124031007752, height: 0.2201904761904762}
- {id: 4, label: ARM_B, length: 0.15052913770626283, volume: 0.08854435831180017,
  height: 0.9194202898550725}
- {id: 5, label: LEG_A, length: 0.19150268031856277, volume: 0.147114556416882, height: 0.20814814814814817}
- {id: 6, label: BODY_LEGS, length: 0.1458825701485495, volume: 0.3592592592592593,
  height: 0.6069230769230769}
- {id: 7, label: BODY, length: 0.032053263857712185, volume: 0.029801894918173987,
  height: 0.8119999999999999}
- {id: 8, label: HEAD, length: 0.0763278170672832, volume: 0.117312661498708, height: 0.92}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [6, 7]
- [7, 8]
