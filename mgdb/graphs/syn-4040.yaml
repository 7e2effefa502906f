id: syn-4040
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_B, length: 0.20159138362805812, volume: 0.10125950866691606,
  height: 0.8135874067937034}
- {id: 1, label: LEG_B, length: 0.20041255986112672, volume: 0.1724653946876169, height: 0.2348686714883898}
- {id: 2, label: HEAD, length: 0.08148061055310163, volume: 0.10574884648958723, height: 0.8017334777898159}
- {id: 3, label: BODY, length: 0.13555998221349738, volume: 0.3364509290435216, height: 0.5299295774647887}
- {id: 4, label: LEG_A, length: 0.2031398463169242, volume: 0.1926674148896371, height: 0.2603621730382294}
- {id: 5, label: ARM_A, length: 0.17781561742729193, volume: 0.09140790622272103,
  height: 0.6624748490945676}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
