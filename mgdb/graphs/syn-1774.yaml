id: syn-1774
topology: ARM_C+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.3549338586321935, volume: 0.22698551569942646, height: 0.27253599114064236}
- {id: 1, label: BODY_ARM, length: 0.1106121711027328, volume: 0.1940313016428502,
  height: 0.677891156462585}
- {id: 2, label: ARM_C, length: 0.07468431435548008, volume: 0.12433168076212696,
  height: 0.8025974025974025}
- {id: 3, label: LEG_A, length: 0.3128973738656738, volume: 0.2303878681831438, height: 0.2858304297328688}
- {id: 4, label: HEAD_UPARM, length: 0.14687228204391997, volume: 0.22426363371245264,
  height: 0.8888888888888888}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
