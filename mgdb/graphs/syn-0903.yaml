id: syn-0903
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2670427468104363, volume: 0.1490566037735849, height: 0.23450292397660819}
- {id: 1, label: BODY_LEGS, length: 0.16501242285311712, volume: 0.41082854799015595,
  height: 0.6464814814814815}
- {id: 2, label: LEG_A, length: 0.2725183876293701, volume: 0.18556193601312554, height: 0.2534366925064599}
- {id: 3, label: HEAD_UPARM, length: 0.09654734897455795, volume: 0.16849876948318293,
  height: 0.9060740740740741}
- {id: 4, label: ARM_A, length: 0.19887909373251858, volume: 0.0860541427399508, height: 0.8087301587301585}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
