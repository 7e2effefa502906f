id: syn-4408
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2130
nodes:
- {id: 0, label: LEG_A, length: 0.24110594495587076, volume: 0.24519166106254203,
  height: 0.2601425438596491}
- {id: 1, label: LEG_B, length: 0.23377706702544113, volume: 0.2398117014122394, height: 0.2894736842105262}
- {id: 2, label: LOWBODY, length: 0.06980872319803687, volume: 0.1893745796906523,
  height: 0.6578947368421053}
- {id: 3, label: ARM_A, length: 0.16001783846133744, volume: 0.07572293207800941,
  height: 0.8981106612685561}
- {id: 4, label: BODY, length: 0.019055847984482798, volume: 0.0203093476798924, height: 0.7719298245614035}
- {id: 5, label: ARM_B, length: 0.17901259915595724, volume: 0.11432414256893074,
  height: 0.6656432748538013}
- {id: 6, label: HEAD, length: 0.07435465509339886, volume: 0.11472763954270343, height: 0.8944444444444444}
- {id: 7, label: UNLABELED, length: 0.02286732412547484, volume: 0.0005379959650302623,
  height: 0.4747807017543859}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
