id: syn-2088
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1759546683366655, volume: 0.10304396843291995, height: 0.6230651069360745}
- {id: 1, label: LOWBODY, length: 0.07092908149568851, volume: 0.19368658399098082,
  height: 0.5663919413919414}
- {id: 2, label: LEG_B, length: 0.2402386005412553, volume: 0.2434423149192033, height: 0.22710622710622713}
- {id: 3, label: BODY, length: 0.019228996634906063, volume: 0.023449830890642613,
  height: 0.6715506715506715}
- {id: 4, label: HEAD, length: 0.08183110095129205, volume: 0.11935362645621946, height: 0.7738095238095237}
- {id: 5, label: LEG_A, length: 0.24023860054125531, volume: 0.23276963547538518,
  height: 0.22710622710622713}
- {id: 6, label: ARM_A, length: 0.1715789514989373, volume: 0.08425403983464863, height: 0.859775641025641}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
