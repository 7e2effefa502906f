id: syn-1313
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15759235210593747, volume: 0.08746915272826983,
  height: 0.7940131912734653}
- {id: 1, label: BODY, length: 0.08988080535100329, volume: 0.21483411022758434, height: 0.6986301369863014}
- {id: 2, label: LEG_B, length: 0.24320626612939508, volume: 0.24540718398683853,
  height: 0.3131115459882584}
- {id: 3, label: UNLABELED, length: 0.016818307404620935, volume: 0.009734027968193037,
  height: 0.821917808219178}
- {id: 4, label: HEAD, length: 0.07328165651460763, volume: 0.10460652591170827, height: 0.9178082191780823}
- {id: 5, label: LEG_A, length: 0.2448099529838771, volume: 0.2521250342747464, height: 0.26997716894977175}
- {id: 6, label: ARM_A, length: 0.17441065951055842, volume: 0.08582396490265974,
  height: 0.7497716894977171}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
