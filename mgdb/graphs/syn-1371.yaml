id: syn-1371
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025357768455952296, volume: 0.002374356944994064,
  height: 0.9128205128205128}
- {id: 1, label: ARM_B, length: 0.1349367737717174, volume: 0.08574066745811898, height: 0.8646723646723646}
- {id: 2, label: LOWARM_A, length: 0.03744723336148085, volume: 0.03060282284659016,
  height: 0.9487179487179487}
- {id: 3, label: UNLABELED, length: 0.011398056820821383, volume: 0.00896979290331091,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.06368374931585219, volume: 0.06780108165149717, height: 0.8653846153846154}
- {id: 5, label: BODY, length: 0.07212095080966693, volume: 0.19496108692784592, height: 0.6597222222222223}
- {id: 6, label: LEG_B, length: 0.23598240579759816, volume: 0.24930747922437677,
  height: 0.2666488603988604}
- {id: 7, label: ARM_A, length: 0.19027155164124573, volume: 0.1239941960163567, height: 0.8989010989010989}
- {id: 8, label: LEG_A, length: 0.2288015100256649, volume: 0.23624851602690938, height: 0.2581378432442262}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
