id: syn-3362
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2810589648668379, volume: 0.21208272859216257, height: 0.24839743589743588}
- {id: 1, label: BODY_ARM, length: 0.1140901252659004, volume: 0.23089017900338657,
  height: 0.6607142857142858}
- {id: 2, label: HEAD_UPARM, length: 0.10926559990515444, volume: 0.185292694726657,
  height: 0.8869047619047618}
- {id: 3, label: LEG_A, length: 0.273231635910449, volume: 0.2525399129172714, height: 0.26517273576097106}
- {id: 4, label: ARM_A, length: 0.22235367405165812, volume: 0.11919448476052251,
  height: 0.7792792792792793}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
