id: syn-1355
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.11190295511880438, volume: 0.27265361242403785,
  height: 0.6797121007647323}
- {id: 1, label: HEAD_UPARM, length: 0.10216395999071527, volume: 0.1573261309925726,
  height: 0.9033119658119658}
- {id: 2, label: LEG_B, length: 0.2910043453943406, volume: 0.21498987170830522, height: 0.2893356643356644}
- {id: 3, label: LEG_A, length: 0.293102343910386, volume: 0.2567184334908845, height: 0.282312925170068}
- {id: 4, label: ARM_A, length: 0.2018263955857538, volume: 0.09831195138419987, height: 0.8322649572649572}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
