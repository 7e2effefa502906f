id: syn-3808
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1740
nodes:
- {id: 0, label: ARM_A, length: 0.16689077007132336, volume: 0.1190688207607175, height: 0.7508888888888889}
- {id: 1, label: LEG_A, length: 0.21639009487934466, volume: 0.16232031548149092,
  height: 0.21163194444444447}
- {id: 2, label: BODY_LEGS, length: 0.12196382752264966, volume: 0.3298562523851928,
  height: 0.6163398692810459}
- {id: 3, label: BODY, length: 0.021399308100304278, volume: 0.02874952296145529,
  height: 0.7796296296296297}
- {id: 4, label: HEAD, length: 0.09531520114760228, volume: 0.12288512911843279, height: 0.8964285714285716}
- {id: 5, label: LEG_B, length: 0.20348771480036662, volume: 0.15659585294491796,
  height: 0.21845878136200714}
- {id: 6, label: ARM_B, length: 0.17455308347840917, volume: 0.08052410634779292,
  height: 0.7287356321839078}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
