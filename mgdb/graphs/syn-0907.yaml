id: syn-0907
topology: HEAD_BODY_ARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.115746493315273, volume: 0.09542517897677667,
  height: 0.5956181533646323}
- {id: 1, label: LEG_B, length: 0.32111013716692083, volume: 0.20569233455561375,
  height: 0.2680636665521585}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.22416617778235667, volume: 0.4349572201850882,
  height: 0.8095238095238094}
- {id: 3, label: LOWARM_A, length: 0.031194685500304978, volume: 0.02619172341540073,
  height: 0.5833333333333333}
- {id: 4, label: LEG_A, length: 0.3077825062351446, volume: 0.23773354286712067, height: 0.2884976525821597}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
