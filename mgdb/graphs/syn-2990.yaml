id: syn-2990
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17277261655086062, volume: 0.11387209909708232,
  height: 0.7024221453287197}
- {id: 1, label: LEG_B, length: 0.23808900012517614, volume: 0.21692411014103424,
  height: 0.26696832579185514}
- {id: 2, label: BODY, length: 0.018771903192923614, volume: 0.02537124095216775,
  height: 0.7725490196078431}
- {id: 3, label: LOWBODY, length: 0.08063241361638963, volume: 0.18521005895082457,
  height: 0.6588235294117647}
- {id: 4, label: HEAD, length: 0.08849389487755667, volume: 0.11872248339676143, height: 0.8997821350762528}
- {id: 5, label: LEG_A, length: 0.22370362339297703, volume: 0.25080217894187, height: 0.2936562860438294}
- {id: 6, label: ARM_A, length: 0.13362009298537295, volume: 0.0850682784866801, height: 0.7527843137254902}
- {id: 7, label: UNLABELED, length: 0.020668080094873642, volume: 0.001343183344526528,
  height: 0.6}
- {id: 8, label: UNLABELED, length: 0.023248375163869663, volume: 0.002686366689053056,
  height: 0.5941176470588235}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
