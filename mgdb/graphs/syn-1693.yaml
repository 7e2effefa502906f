id: syn-1693
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: BODY, length: 0.09309805568451676, volume: 0.2080736675658078, height: 0.6669281045751635}
- {id: 1, label: LEG_B, length: 0.21970605181911365, volume: 0.21830527392800672,
  height: 0.2934472934472933}
- {id: 2, label: ARM_B, length: 0.16299873865894596, volume: 0.1085480420426007, height: 0.6909523809523809}
- {id: 3, label: HEAD, length: 0.07919264624550339, volume: 0.12305832015626453, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.2697390583321442, volume: 0.24732583015533438, height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.17526544925977589, volume: 0.09468886615198586,
  height: 0.6726881720430106}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
