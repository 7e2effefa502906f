id: syn-4334
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_A, length: 0.13898301137362012, volume: 0.10615404802519354,
  height: 0.60824016563147}
- {id: 1, label: LEG_A, length: 0.20369249585951246, volume: 0.14171368586799632,
  height: 0.23211233211233218}
- {id: 2, label: LEG_B, length: 0.03188816004524564, volume: 0.062065345755150235,
  height: 0.5428571428571428}
- {id: 3, label: LOWBODY, length: 0.052140075731623554, volume: 0.023487731268862354,
  height: 0.6939285714285713}
- {id: 4, label: LOWBODY, length: 0.06828390947720604, volume: 0.14906180291300355,
  height: 0.6642063492063491}
- {id: 5, label: BODY, length: 0.01853127063934859, volume: 0.01837029261251804, height: 0.7695238095238097}
- {id: 6, label: HEAD_UPARM, length: 0.09597312615923631, volume: 0.17740454008660278,
  height: 0.8928571428571429}
- {id: 7, label: LEG_A, length: 0.23909183072908902, volume: 0.23041595591129774,
  height: 0.291609977324263}
- {id: 8, label: ARM_B, length: 0.1514161199851183, volume: 0.0913265975593754, height: 0.6464285714285712}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
