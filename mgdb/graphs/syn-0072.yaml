id: syn-0072
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1803010589885429, volume: 0.10358688930117503, height: 0.6810035842293906}
- {id: 1, label: LEG_B, length: 0.24823424060152846, volume: 0.23577612863327152,
  height: 0.27234299516908206}
- {id: 2, label: LOWBODY, length: 0.07659139368596703, volume: 0.20346320346320346,
  height: 0.6666666666666666}
- {id: 3, label: BODY, length: 0.020120715471151896, volume: 0.015615337043908474,
  height: 0.7858796296296297}
- {id: 4, label: HEAD, length: 0.07725809087439837, volume: 0.11286332714904143, height: 0.9090608465608466}
- {id: 5, label: LEG_A, length: 0.22821006597521648, volume: 0.23979591836734696,
  height: 0.3048780487804878}
- {id: 6, label: ARM_A, length: 0.16928443440319488, volume: 0.0888991960420532, height: 0.6754469987228608}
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
