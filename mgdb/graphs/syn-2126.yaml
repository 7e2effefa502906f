id: syn-2126
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15896132978421673, volume: 0.12124823117598868,
  height: 0.8379310344827587}
- {id: 1, label: BODY, length: 0.08308019118432491, volume: 0.1995233484769494, height: 0.5862068965517242}
- {id: 2, label: LEG_B, length: 0.23540608203908303, volume: 0.23437849110002232,
  height: 0.2531408714247528}
- {id: 3, label: UNLABELED, length: 0.014778271349815172, volume: 0.009011692857674834,
  height: 0.6909323116219667}
- {id: 4, label: HEAD, length: 0.06628715527261148, volume: 0.11201310791688389, height: 0.7810197465369879}
- {id: 5, label: LEG_A, length: 0.24709700240307175, volume: 0.23400610709763908,
  height: 0.23688155922038978}
- {id: 6, label: ARM_A, length: 0.14370388709559329, volume: 0.08676547255529903,
  height: 0.6455938697318008}
- {id: 7, label: UNLABELED, length: 0.026205546859309713, volume: 0.0017129664109629848,
  height: 0.5172413793103449}
- {id: 8, label: UNLABELED, length: 0.024480534011973875, volume: 0.0013405824085797274,
  height: 0.5172413793103449}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
