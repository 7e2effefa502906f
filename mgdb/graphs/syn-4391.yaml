id: syn-4391
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1620
nodes:
- {id: 0, label: LEG_B, length: 0.23849822286070513, volume: 0.23796185140722959,
  height: 0.24019088016967116}
- {id: 1, label: LOWBODY, length: 0.08381932140363954, volume: 0.2107509670534881,
  height: 0.6097560975609756}
- {id: 2, label: LEG_A, length: 0.24731390623651642, volume: 0.2354275043350674, height: 0.23430202387130247}
- {id: 3, label: ARM_B, length: 0.18785466372029067, volume: 0.09243697478991598,
  height: 0.8433689024390243}
- {id: 4, label: BODY, length: 0.012336615717154933, volume: 0.014539148992930509,
  height: 0.7195121951219512}
- {id: 5, label: HEAD, length: 0.06934806890152063, volume: 0.11484593837535015, height: 0.8109756097560975}
- {id: 6, label: ARM_A, length: 0.16082920116017269, volume: 0.09403761504601842,
  height: 0.6785714285714286}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
