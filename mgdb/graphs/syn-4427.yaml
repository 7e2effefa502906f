id: syn-4427
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2430
nodes:
- {id: 0, label: LEG_A, length: 0.22659847010086828, volume: 0.13219536506354346,
  height: 0.19864534754608035}
- {id: 1, label: ARM_A, length: 0.09640441022130175, volume: 0.08360328930974334,
  height: 0.690295358649789}
- {id: 2, label: BODY_LEGS, length: 0.15418565160026804, volume: 0.3722900573137304,
  height: 0.6072823878731051}
- {id: 3, label: ARM_B, length: 0.043806477503974615, volume: 0.08534762023423871,
  height: 0.810126582278481}
- {id: 4, label: LEG_B, length: 0.2251240767307852, volume: 0.1445302766010466, height: 0.20968120018752923}
- {id: 5, label: HEAD, length: 0.07970937296198252, volume: 0.11325691502616496, height: 0.9240506329113924}
- {id: 6, label: ARM_A, length: 0.17417154088081968, volume: 0.06877647645153251,
  height: 0.7360525082044069}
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
