id: syn-4566
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_26:15'
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_B, length: 0.18001053516089663, volume: 0.10026041666666669,
  height: 0.7577825670498084}
- {id: 1, label: LEG_B, length: 0.21153901096360128, volume: 0.20668402777777778,
  height: 0.25047483380816715}
- {id: 2, label: BODY, length: 0.08991748332593662, volume: 0.24019097222222224, height: 0.6393654684095861}
- {id: 3, label: HEAD, length: 0.0879262229140795, volume: 0.13784722222222223, height: 0.8882761437908496}
- {id: 4, label: ARM_A, length: 0.1567006473152211, volume: 0.10842013888888889, height: 0.7654469373219372}
- {id: 5, label: LEG_A, length: 0.22916125049463607, volume: 0.2052951388888889, height: 0.2511870845204179}
- {id: 6, label: UNLABELED, length: 0.020749271618996545, volume: 0.0006944444444444445,
  height: 0.6967592592592593}
- {id: 7, label: UNLABELED, length: 0.023995578206632315, volume: 0.0006076388888888889,
  height: 0.6759259259259258}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
