id: syn-1779
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2086853476004872, volume: 0.11402061855670101, height: 0.7227550130775937}
- {id: 1, label: BODY_LEGS, length: 0.1609792818429346, volume: 0.42927835051546387,
  height: 0.5743243243243242}
- {id: 2, label: BODY, length: 0.023737381357136326, volume: 0.023814432989690715,
  height: 0.7792792792792793}
- {id: 3, label: HEAD, length: 0.08929755838595274, volume: 0.13391752577319585, height: 0.9051051051051049}
- {id: 4, label: LEG_A, length: 0.17206563750411877, volume: 0.10762886597938143,
  height: 0.19594594594594594}
- {id: 5, label: ARM_A, length: 0.17433320752931364, volume: 0.09824742268041235,
  height: 0.775608942275609}
- {id: 6, label: LEG_B, length: 0.17090158578005665, volume: 0.09309278350515462,
  height: 0.22505197505197502}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
