id: syn-0044
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.1911154637595365, volume: 0.09889276505384499, height: 0.8450980392156864}
- {id: 1, label: LOWBODY, length: 0.07314816430273674, volume: 0.1519793720612771,
  height: 0.6058823529411765}
- {id: 2, label: BODY, length: 0.012833870012210875, volume: 0.011224025481571363,
  height: 0.6941176470588235}
- {id: 3, label: HEAD, length: 0.08410255756609274, volume: 0.11254360685575611, height: 0.7941176470588236}
- {id: 4, label: LEG_B, length: 0.2517047229950082, volume: 0.24435006825420902, height: 0.258641130870953}
- {id: 5, label: BODY_ARM, length: 0.12383540227617626, volume: 0.15698468072197785,
  height: 0.631932773109244}
- {id: 6, label: LOWBODY, length: 0.015571304304058436, volume: 0.014712573942059761,
  height: 0.515032679738562}
- {id: 7, label: LEG_A, length: 0.24768851478418016, volume: 0.2093129076293038, height: 0.2420677361853832}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
