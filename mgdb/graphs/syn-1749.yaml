id: syn-1749
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15812363501237658, volume: 0.10964581763376034,
  height: 0.7313140446051837}
- {id: 1, label: LOWBODY, length: 0.08136869318953553, volume: 0.1941409193669932,
  height: 0.665084388185654}
- {id: 2, label: LEG_B, length: 0.24657494819111447, volume: 0.220422004521477, height: 0.2798276326420684}
- {id: 3, label: HEAD, length: 0.09094466813322706, volume: 0.11963074604370762, height: 0.8987341772151898}
- {id: 4, label: BODY, length: 0.013193165839637467, volume: 0.01931047475508666,
  height: 0.7834036568213782}
- {id: 5, label: LEG_A, length: 0.2432836222018961, volume: 0.2481160512434062, height: 0.29667721518987344}
- {id: 6, label: ARM_A, length: 0.16651126743221287, volume: 0.08873398643556894,
  height: 0.7324312527280662}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
