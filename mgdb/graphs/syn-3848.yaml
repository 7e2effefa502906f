id: syn-3848
topology: ARM+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.18347829568791327, volume: 0.08252427184466019,
  height: 0.7050989345509894}
- {id: 1, label: HEAD, length: 0.08152941171014567, volume: 0.1412876852324987, height: 0.9306766293067661}
- {id: 2, label: BODY_LEGS, length: 0.20929108690636372, volume: 0.4690853346959632,
  height: 0.6642204827136333}
- {id: 3, label: LEG_A, length: 0.24984704948177971, volume: 0.14754726622381195,
  height: 0.2337899543378995}
- {id: 4, label: LEG_B, length: 0.27585415621379766, volume: 0.1595554420030659, height: 0.21552511415525114}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
