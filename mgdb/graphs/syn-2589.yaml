id: syn-2589
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2296826209380333, volume: 0.24435970765808704, height: 0.46096096096096095}
- {id: 1, label: ARM_B, length: 0.15622664848323234, volume: 0.07425060904565194,
  height: 0.8494874184529358}
- {id: 2, label: BODY, length: 0.02553621009190241, volume: 0.04798220527486494, height: 0.8513513513513513}
- {id: 3, label: LOWBODY, length: 0.069088186673453, volume: 0.1540091092045334, height: 0.7223294723294723}
- {id: 4, label: HEAD, length: 0.08311766091548554, volume: 0.12011439466158244, height: 0.9495495495495497}
- {id: 5, label: LEG_A, length: 0.26206374603259386, volume: 0.25431628005507884,
  height: 0.28161494828161493}
- {id: 6, label: ARM_A, length: 0.17428492686529942, volume: 0.10496769410020122,
  height: 0.8474903474903475}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
