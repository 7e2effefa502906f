id: syn-4375
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 870
nodes:
- {id: 0, label: BODY, length: 0.02019673955333932, volume: 0.03237456468463821, height: 0.8037974683544303}
- {id: 1, label: HEAD, length: 0.08132585714103169, volume: 0.10731329807816331, height: 0.9113924050632911}
- {id: 2, label: ARM_B, length: 0.1607052269049232, volume: 0.07971107958209726, height: 0.7496483825597747}
- {id: 3, label: ARM_A, length: 0.16589370771339107, volume: 0.09609183541854767,
  height: 0.840244434744653}
- {id: 4, label: BODY_LEGS, length: 0.13046777292048287, volume: 0.3660518508964273,
  height: 0.6265822784810128}
- {id: 5, label: LEG_A, length: 0.21870443345656612, volume: 0.16006707081129887,
  height: 0.2243670886075949}
- {id: 6, label: LEG_B, length: 0.22270626231026572, volume: 0.15839030052882755,
  height: 0.21765977153442415}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
