id: syn-0889
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19265858458104346, volume: 0.10053607522629407,
  height: 0.765455304928989}
- {id: 1, label: LEG_A, length: 0.20270053437150565, volume: 0.20432375428420776,
  height: 0.28125}
- {id: 2, label: LOWBODY, length: 0.06427981219514171, volume: 0.11890324281571317,
  height: 0.5888888888888889}
- {id: 3, label: BODY_LEGS, length: 0.24974758581504541, volume: 0.3440548378592144,
  height: 0.290448343079922}
- {id: 4, label: BODY, length: 0.02320831673918808, volume: 0.022058177344230604,
  height: 0.7090643274853801}
- {id: 5, label: HEAD, length: 0.09668566434960665, volume: 0.12479128218648389, height: 0.868421052631579}
- {id: 6, label: ARM_A, length: 0.17071950194846897, volume: 0.08533263028385624,
  height: 0.8645614035087721}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
