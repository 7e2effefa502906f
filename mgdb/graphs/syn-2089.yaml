id: syn-2089
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: UNLABELED, length: 0.02553897648659391, volume: 0.0014310461700685398,
  height: 0.9759689922480621}
- {id: 1, label: UNLABELED, length: 0.021165898151828344, volume: 0.0009791368532047905,
  height: 0.9699612403100775}
- {id: 2, label: ARM_B, length: 0.17047008575103817, volume: 0.11214882880168714,
  height: 0.8025678294573644}
- {id: 3, label: LEG_B, length: 0.22888576696603558, volume: 0.24448294042328844,
  height: 0.24031007751937988}
- {id: 4, label: BODY, length: 0.06313430037494007, volume: 0.17428635987045268, height: 0.593798449612403}
- {id: 5, label: HEAD, length: 0.09121126073894838, volume: 0.12826692776982754, height: 0.8011015911872704}
- {id: 6, label: LEG_A, length: 0.22888576696603552, volume: 0.23378775325751303,
  height: 0.24031007751937988}
- {id: 7, label: ARM_A, length: 0.1707079445645801, volume: 0.10461700685395799, height: 0.6590397599399849}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
