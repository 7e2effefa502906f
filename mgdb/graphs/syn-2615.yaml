id: syn-2615
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.11572693667732828, volume: 0.08211264699814319,
  height: 0.7061931938279432}
- {id: 1, label: BODY, length: 0.08831186708855826, volume: 0.16855787084794718, height: 0.657128514056225}
- {id: 2, label: UNLABELED, length: 0.014470375752866941, volume: 0.0070146482360222825,
  height: 0.7697456492637217}
- {id: 3, label: HEAD_UPARM, length: 0.10357126042646381, volume: 0.15659170621002683,
  height: 0.891566265060241}
- {id: 4, label: LEG_B, length: 0.27285362422604964, volume: 0.24871054260367237,
  height: 0.28868414835813844}
- {id: 5, label: ARM_A, length: 0.1454364597249088, volume: 0.12151846502991542, height: 0.7310843373493976}
- {id: 6, label: LEG_A, length: 0.25962947610382436, volume: 0.21549412007427274,
  height: 0.272289156626506}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
