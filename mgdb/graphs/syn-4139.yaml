id: syn-4139
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.1994764614300233, volume: 0.10810435747987789, height: 0.780281690140845}
- {id: 1, label: LOWBODY, length: 0.07693957876318455, volume: 0.18179295031917844,
  height: 0.6619718309859155}
- {id: 2, label: BODY, length: 0.016890937833166458, volume: 0.02456286427976686,
  height: 0.7816901408450704}
- {id: 3, label: HEAD, length: 0.0745602068643643, volume: 0.1169858451290591, height: 0.9014084507042254}
- {id: 4, label: LEG_B, length: 0.22531801646272107, volume: 0.2472939217318901, height: 0.2890845070422536}
- {id: 5, label: ARM_A, length: 0.1564454187051136, volume: 0.08395781293366639, height: 0.8961919666145018}
- {id: 6, label: LEG_A, length: 0.2503693799414267, volume: 0.2373022481265612, height: 0.2793973141172617}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
