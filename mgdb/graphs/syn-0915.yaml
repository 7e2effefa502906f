id: syn-0915
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.21966981882960368, volume: 0.1269273127753304, height: 0.7343189964157706}
- {id: 1, label: BODY_ARM, length: 0.09664519445148201, volume: 0.20282672540381788,
  height: 0.6736111111111112}
- {id: 2, label: HEAD_UPARM, length: 0.12122458493116581, volume: 0.20383627019089573,
  height: 0.8819444444444445}
- {id: 3, label: LEG_B, length: 0.2822597857867722, volume: 0.24412628487518354, height: 0.29861111111111105}
- {id: 4, label: LEG_A, length: 0.28020061600097634, volume: 0.22228340675477237,
  height: 0.2916666666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
