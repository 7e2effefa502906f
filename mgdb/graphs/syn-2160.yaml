id: syn-2160
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20924404591893542, volume: 0.10956711531465989,
  height: 0.7147727272727274}
- {id: 1, label: LEG_B, length: 0.22067674707526763, volume: 0.1749727173517643, height: 0.24468749999999995}
- {id: 2, label: BODY, length: 0.013025225459205645, volume: 0.014841760640232814,
  height: 0.7625000000000001}
- {id: 3, label: BODY_LEGS, length: 0.10052236532174132, volume: 0.2939978173881412,
  height: 0.6187499999999999}
- {id: 4, label: HEAD_UPARM, length: 0.10782173353213123, volume: 0.15569297926518738,
  height: 0.8875000000000001}
- {id: 5, label: LEG_A, length: 0.22697527611153992, volume: 0.168424881775191, height: 0.24375000000000002}
- {id: 6, label: ARM_A, length: 0.12173460658117899, volume: 0.08250272826482359,
  height: 0.7601190476190477}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
