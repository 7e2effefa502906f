id: syn-2611
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2695012119735178, volume: 0.23232427949409082, height: 0.29006410256410253}
- {id: 1, label: LOWARM_A, length: 0.07758767267510405, volume: 0.05152394775036284,
  height: 0.6052350427350426}
- {id: 2, label: ARM_A, length: 0.15709678436435123, volume: 0.07795977607298363,
  height: 0.7916666666666667}
- {id: 3, label: BODY_ARM, length: 0.11741171999413814, volume: 0.2651876425461331,
  height: 0.7304639804639803}
- {id: 4, label: LEG_A, length: 0.28833015259849587, volume: 0.21573709309558367,
  height: 0.2924358974358975}
- {id: 5, label: HEAD_UPARM, length: 0.09007245839439283, volume: 0.15726726104084596,
  height: 0.9250493096646943}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
