id: syn-0058
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14919970241918473, volume: 0.08761755485893417,
  height: 0.8899782135076253}
- {id: 1, label: LEG_B, length: 0.22427655966689347, volume: 0.24467084639498432,
  height: 0.4320728291316527}
- {id: 2, label: BODY, length: 0.08010111237203076, volume: 0.2072100313479624, height: 0.7288602941176471}
- {id: 3, label: HEAD, length: 0.09374421327216807, volume: 0.120846394984326, height: 0.951797385620915}
- {id: 4, label: LEG_A, length: 0.23693048224578495, volume: 0.2421630094043887, height: 0.30882352941176466}
- {id: 5, label: ARM_A, length: 0.17424458577336083, volume: 0.095141065830721, height: 0.8889943074003795}
- {id: 6, label: UNLABELED, length: 0.04150334425057711, volume: 0.0023510971786833857,
  height: 0.9411764705882354}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
