id: syn-3355
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1747617445752998, volume: 0.12647163753121657, height: 0.6479971641261965}
- {id: 1, label: BODY_LEGS, length: 0.10905763735137305, volume: 0.28570579141396124,
  height: 0.5989010989010989}
- {id: 2, label: HEAD, length: 0.07463251011972999, volume: 0.12308241170174812, height: 0.8406593406593407}
- {id: 3, label: BODY, length: 0.023436972113223847, volume: 0.032584136044713996,
  height: 0.7362637362637362}
- {id: 4, label: LEG_B, length: 0.21308791724002077, volume: 0.17487216078011653,
  height: 0.2590266875981162}
- {id: 5, label: ARM_A, length: 0.1656087376685775, volume: 0.08609822808895232, height: 0.8751962323390896}
- {id: 6, label: LEG_A, length: 0.2394144809317752, volume: 0.17118563443929125, height: 0.24175824175824176}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
