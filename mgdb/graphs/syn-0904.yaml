id: syn-0904
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2749302718433723, volume: 0.20015963107484924, height: 0.24027436527436524}
- {id: 1, label: BODY_ARM, length: 0.12522826999570488, volume: 0.28166016317843207,
  height: 0.6486486486486487}
- {id: 2, label: HEAD_UPARM, length: 0.12365934372572059, volume: 0.1855267825470025,
  height: 0.8848848848848848}
- {id: 3, label: LEG_A, length: 0.27254525396614143, volume: 0.2348350478893225, height: 0.25300300300300294}
- {id: 4, label: ARM_A, length: 0.20363686046906088, volume: 0.09781837531039377,
  height: 0.7831402831402832}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
