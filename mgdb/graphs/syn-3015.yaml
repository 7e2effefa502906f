id: syn-3015
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18023207034382355, volume: 0.09172716273442225,
  height: 0.827781715095677}
- {id: 1, label: LEG_A, length: 0.15841906238050202, volume: 0.08000604960677556,
  height: 0.13626921479019524}
- {id: 2, label: BODY_LEGS, length: 0.21598861795684307, volume: 0.5141409558378706,
  height: 0.536144578313253}
- {id: 3, label: LEG_B, length: 0.1360783721695029, volume: 0.0676043557168784, height: 0.14680946006247214}
- {id: 4, label: UNLABELED, length: 0.013725897951251863, volume: 0.007486388384754991,
  height: 0.783132530120482}
- {id: 5, label: HEAD, length: 0.095007909088612, volume: 0.11637931034482757, height: 0.8975903614457832}
- {id: 6, label: ARM_A, length: 0.20054807010946463, volume: 0.12265577737447064,
  height: 0.828394659719961}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
