id: syn-0472
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.28445738352630745, volume: 0.22631042680855878,
  height: 0.28300032754667537}
- {id: 1, label: BODY_ARM, length: 0.10924938518364836, volume: 0.2731801200045284,
  height: 0.7042253521126759}
- {id: 2, label: HEAD_UPARM, length: 0.07991514231162973, volume: 0.15928902977470846,
  height: 0.915492957746479}
- {id: 3, label: LEG_A, length: 0.30289355134272916, volume: 0.2468017661043813, height: 0.27587262706674825}
- {id: 4, label: ARM_A, length: 0.2234845376356853, volume: 0.09441865730782292, height: 0.8562551781275891}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
