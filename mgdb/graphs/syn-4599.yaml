id: syn-4599
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 645
nodes:
- {id: 0, label: LOWARM_A, length: 0.06989025934099216, volume: 0.07764952780692552,
  height: 0.5498357064622125}
- {id: 1, label: LEG_B, length: 0.22192755534034783, volume: 0.1306400839454355, height: 0.20605498918751927}
- {id: 2, label: BODY_LEGS, length: 0.08390564950047699, volume: 0.1523759556288413,
  height: 0.5060240963855421}
- {id: 3, label: BODY_ARM, length: 0.11662684674646634, volume: 0.2191575475940639,
  height: 0.6867469879518072}
- {id: 4, label: LEG_A, length: 0.2421366248159057, volume: 0.14240743516714138, height: 0.20120481927710845}
- {id: 5, label: HEAD_UPARM, length: 0.106342144499824, volume: 0.18602908109728677,
  height: 0.8975903614457832}
- {id: 6, label: ARM_A, length: 0.159170919755987, volume: 0.09174036876030582, height: 0.6983317886932345}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
