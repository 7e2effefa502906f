id: syn-0430
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.043575316720102446, volume: 0.002037752037752038,
  height: 0.5496031746031746}
- {id: 1, label: ARM_B, length: 0.1524832400737066, volume: 0.08247533247533248, height: 0.7088675213675212}
- {id: 2, label: HEAD, length: 0.0742802429708251, volume: 0.11261261261261261, height: 0.9097222222222223}
- {id: 3, label: UNLABELED, length: 0.012632394924863377, volume: 0.00546975546975547,
  height: 0.8055555555555556}
- {id: 4, label: BODY, length: 0.08866801570914437, volume: 0.2217932217932218, height: 0.6800108932461875}
- {id: 5, label: ARM_A, length: 0.14988216964546686, volume: 0.10413985413985415,
  height: 0.7904589371980676}
- {id: 6, label: LEG_B, length: 0.22427870181276374, volume: 0.23316173316173316,
  height: 0.2712742504409171}
- {id: 7, label: LEG_A, length: 0.2541999181431276, volume: 0.23830973830973834, height: 0.27358906525573196}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
