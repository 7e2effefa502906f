id: syn-1762
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.21012494229993484, volume: 0.12639368524913666,
  height: 0.7430426716141002}
- {id: 1, label: BODY_ARM, length: 0.09250915301258132, volume: 0.1898371978293044,
  height: 0.6877344877344878}
- {id: 2, label: HEAD_UPARM, length: 0.12519050035334373, volume: 0.20414405525407006,
  height: 0.8896103896103895}
- {id: 3, label: LEG_B, length: 0.2992261521212204, volume: 0.2359151455352738, height: 0.2923019009975531}
- {id: 4, label: LEG_A, length: 0.27294925221291977, volume: 0.2437099161322151, height: 0.3241719520789289}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
