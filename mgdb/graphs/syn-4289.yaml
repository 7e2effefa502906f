id: syn-4289
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 30
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.07563513525037993, volume: 0.1542025148908008,
  height: 0.9392059553349874}
- {id: 1, label: ARM_A, length: 0.07248684177799065, volume: 0.06896095301125083,
  height: 0.8136200716845878}
- {id: 2, label: BODY, length: 0.02748358758350298, volume: 0.028590337524818005,
  height: 0.8225806451612904}
- {id: 3, label: ARM_B, length: 0.16479417054514758, volume: 0.1156849768365321, height: 0.7148617511520736}
- {id: 4, label: LOWBODY, length: 0.0672569462796489, volume: 0.13037723362011913,
  height: 0.7082111436950146}
- {id: 5, label: UNLABELED, length: 0.05708990008108202, volume: 0.009265387160820648,
  height: 0.6603128054740959}
- {id: 6, label: LOWBODY, length: 0.05425016776090863, volume: 0.05545996029119788,
  height: 0.6700268817204301}
- {id: 7, label: LEG_A, length: 0.22781426491500928, volume: 0.18491065519523495,
  height: 0.2773406766325728}
- {id: 8, label: LEG_B, length: 0.25318898580633004, volume: 0.2525479814692257, height: 0.3075768942235558}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
