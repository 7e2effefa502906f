id: syn-2630
topology: ARM_C+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 2
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.32244439576525147, volume: 0.22256519425226184,
  height: 0.3094198945262776}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.1197138508588643, volume: 0.22086216072378925,
  height: 0.9095022624434389}
- {id: 2, label: BODY_ARM, length: 0.11322781085830991, volume: 0.21170835550824904,
  height: 0.7110042735042734}
- {id: 3, label: LEG_A, length: 0.3532545115849854, volume: 0.2443853113358169, height: 0.31319855358316895}
- {id: 4, label: ARM_C, length: 0.09135943093258891, volume: 0.10047897817988291,
  height: 0.8151709401709402}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
