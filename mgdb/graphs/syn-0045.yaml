id: syn-0045
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23456857786436716, volume: 0.26082817705854355,
  height: 0.2820972886762361}
- {id: 1, label: ARM_B, length: 0.18589498936491092, volume: 0.10804378867206091,
  height: 0.859366157328806}
- {id: 2, label: BODY, length: 0.08371198378125497, volume: 0.2094240837696335, height: 0.6456140350877193}
- {id: 3, label: HEAD, length: 0.0865221651953102, volume: 0.12200539425670316, height: 0.867251461988304}
- {id: 4, label: LEG_A, length: 0.2294222231237881, volume: 0.22417896239885768, height: 0.2767436884895164}
- {id: 5, label: ARM_A, length: 0.17988006067036866, volume: 0.07551959384420118,
  height: 0.6722625529340592}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
