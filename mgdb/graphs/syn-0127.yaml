id: syn-0127
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.16879553330707361, volume: 0.11319528275605906,
  height: 0.8205705705705706}
- {id: 1, label: LEG_B, length: 0.2613157456908857, volume: 0.2442195189896926, height: 0.27871621621621623}
- {id: 2, label: BODY, length: 0.07904307813938594, volume: 0.1920326864147089, height: 0.703232644409115}
- {id: 3, label: HEAD_UPARM, length: 0.2299578570928833, volume: 0.21552604698672115,
  height: 0.9570999570999571}
- {id: 4, label: LEG_A, length: 0.2608877857697713, volume: 0.23502646485281825, height: 0.27871621621621623}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
