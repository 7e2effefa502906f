id: syn-2949
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1471812487819292, volume: 0.077035667514059, height: 0.7987185497734018}
- {id: 1, label: BODY, length: 0.02542103124438371, volume: 0.03998151143979662, height: 0.7925457102672293}
- {id: 2, label: LEG_B, length: 0.23859126250840065, volume: 0.2517525614359448, height: 0.3260869565217391}
- {id: 3, label: LOWBODY, length: 0.0666417643209248, volume: 0.14536630459902933,
  height: 0.6772151898734178}
- {id: 4, label: HEAD, length: 0.07605339359269285, volume: 0.11609275094368693, height: 0.921237693389592}
- {id: 5, label: LEG_A, length: 0.23512593795491277, volume: 0.2511362760958324, height: 0.2858227848101266}
- {id: 6, label: ARM_A, length: 0.1725108632042897, volume: 0.1155535012710885, height: 0.7757120253164557}
- {id: 7, label: UNLABELED, length: 0.017503188043464346, volume: 0.001001463677682767,
  height: 0.6234177215189872}
- {id: 8, label: UNLABELED, length: 0.020971310349001824, volume: 0.0020799630228795934,
  height: 0.6075949367088607}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
- [6, 7]
- [6, 8]
- [7, 8]
