id: syn-4432
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2580
nodes:
- {id: 0, label: LOWARM_A, length: 0.057151314691485426, volume: 0.01382607572037731,
  height: 0.625}
- {id: 1, label: UNLABELED, length: 0.018829032778086056, volume: 0.0011629409484429515,
  height: 0.6937499999999999}
- {id: 2, label: ARM_A, length: 0.07598034746957148, volume: 0.08683292415040703,
  height: 0.7385416666666664}
- {id: 3, label: BODY, length: 0.018829032778086098, volume: 0.020932937071973124,
  height: 0.79375}
- {id: 4, label: HEAD, length: 0.0719917389797868, volume: 0.10815350820519448, height: 0.8874999999999997}
- {id: 5, label: BODY_LEGS, length: 0.17234802260812127, volume: 0.3807985527845975,
  height: 0.60625}
- {id: 6, label: LEG_A, length: 0.1976987797767044, volume: 0.14808114743506912, height: 0.21874999999999997}
- {id: 7, label: ARM_B, length: 0.1682290438972966, volume: 0.08657449282853082, height: 0.9206896551724136}
- {id: 8, label: LEG_B, length: 0.2189426870208619, volume: 0.15363742085540769, height: 0.20723684210526314}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
