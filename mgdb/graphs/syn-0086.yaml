id: syn-0086
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.20819387515846308, volume: 0.10427679000480536,
  height: 0.7460826210826209}
- {id: 1, label: BODY_ARM, length: 0.09609987206728351, volume: 0.21576165305141756,
  height: 0.701388888888889}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10684785995045583, volume: 0.19718084254364884,
  height: 0.9024691358024692}
- {id: 3, label: LEG_B, length: 0.2841899069495312, volume: 0.24010892199263173, height: 0.31261022927689586}
- {id: 4, label: LEG_A, length: 0.3046684858742663, volume: 0.24267179240749637, height: 0.30534979423868314}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
