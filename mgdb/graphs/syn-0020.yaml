id: syn-0020
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.17881828824750357, volume: 0.12589147286821706,
  height: 0.9058064516129031}
- {id: 1, label: LEG_B, length: 0.24848810010555558, volume: 0.24744186046511626,
  height: 0.25617021276595736}
- {id: 2, label: BODY, length: 0.07903080120731239, volume: 0.2048062015503876, height: 0.6674509803921569}
- {id: 3, label: HEAD, length: 0.06593478298064233, volume: 0.07116279069767442, height: 0.878974358974359}
- {id: 4, label: LEG_A, length: 0.24890973921148257, volume: 0.23550387596899225,
  height: 0.25617021276595736}
- {id: 5, label: ARM_A, length: 0.17881828824750357, volume: 0.11519379844961242,
  height: 0.9058064516129031}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
