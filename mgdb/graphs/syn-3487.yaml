id: syn-3487
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_C, length: 0.2738666382589773, volume: 0.20394008276505216, height: 0.7869166666666667}
- {id: 1, label: LEG_B, length: 0.2236632169700212, volume: 0.23168386081482775, height: 0.2820652173913044}
- {id: 2, label: LOWBODY, length: 0.049822256336190134, volume: 0.049367605059159526,
  height: 0.6979166666666667}
- {id: 3, label: BODY, length: 0.05468794874999433, volume: 0.03048318470595093, height: 0.831060606060606}
- {id: 4, label: LOWBODY, length: 0.05270389045054947, volume: 0.11027568922305764,
  height: 0.6312499999999999}
- {id: 5, label: LOWBODY, length: 0.028214850393811393, volume: 0.01981698432126829,
  height: 0.7340277777777778}
- {id: 6, label: HEAD, length: 0.0760853077252021, volume: 0.1236812962639156, height: 0.8987745098039215}
- {id: 7, label: LEG_A, length: 0.24095589111525423, volume: 0.2307512968467681, height: 0.2536764705882352}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
