id: syn-4469
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1635
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1635
nodes:
- {id: 0, label: ARM_A, length: 0.1314815311631893, volume: 0.10152505446623093, height: 0.6423936553713049}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.13098532557668763, volume: 0.23729847494553377,
  height: 0.8760600130463145}
- {id: 2, label: BODY, length: 0.06573231168391926, volume: 0.08130718954248366, height: 0.6712328767123287}
- {id: 3, label: LEG_A, length: 0.2714377344896344, volume: 0.22082788671023962, height: 0.26154826377827334}
- {id: 4, label: LOWBODY, length: 0.029713279362431726, volume: 0.04043572984749455,
  height: 0.5753424657534247}
- {id: 5, label: LEG_B, length: 0.2473028075018569, volume: 0.2236165577342048, height: 0.2684279191128505}
- {id: 6, label: LOWARM_A, length: 0.12334701022228092, volume: 0.09498910675381264,
  height: 0.6073059360730594}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
