id: syn-4228
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.147100016860201, volume: 0.10549169859514686, height: 0.7568421052631578}
- {id: 1, label: BODY, length: 0.14999596755609895, volume: 0.3257982120051085, height: 0.6189473684210526}
- {id: 2, label: HEAD, length: 0.08564945341932931, volume: 0.11162196679438058, height: 0.9004934210526315}
- {id: 3, label: LEG_B, length: 0.2303478856454246, volume: 0.1767560664112388, height: 0.25346260387811625}
- {id: 4, label: LEG_A, length: 0.2102225059886756, volume: 0.16615581098339718, height: 0.23026315789473684}
- {id: 5, label: ARM_A, length: 0.1766841705302705, volume: 0.11417624521072796, height: 0.740253411306043}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
