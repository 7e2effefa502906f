id: syn-2577
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2396107064612862, volume: 0.25032439446366783, height: 0.28608470181503887}
- {id: 1, label: BODY, length: 0.0855182002822236, volume: 0.20361159169550175, height: 0.6579275905118601}
- {id: 2, label: LEG_A, length: 0.2330403167395241, volume: 0.23259083044982704, height: 0.3038293969273102}
- {id: 3, label: ARM_B, length: 0.19343501303724256, volume: 0.11213235294117647,
  height: 0.8557546310355297}
- {id: 4, label: HEAD, length: 0.08663481073427237, volume: 0.11862024221453286, height: 0.8701622971285893}
- {id: 5, label: ARM_A, length: 0.16176095274545124, volume: 0.08272058823529413,
  height: 0.6962667633200434}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
