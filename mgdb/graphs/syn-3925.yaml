id: syn-3925
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2520
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2520
nodes:
- {id: 0, label: LEG_A, length: 0.2258294566738595, volume: 0.20354934122075827, height: 0.28583042973286876}
- {id: 1, label: LOWBODY, length: 0.08728849414104543, volume: 0.22398494218876044,
  height: 0.677891156462585}
- {id: 2, label: LEG_B, length: 0.20976370333379246, volume: 0.19723043828986286,
  height: 0.3492997198879552}
- {id: 3, label: ARM_B, length: 0.19695858118851312, volume: 0.13498252218338264,
  height: 0.7271889400921658}
- {id: 4, label: BODY, length: 0.03597393101605782, volume: 0.05431567625705835, height: 0.8071428571428572}
- {id: 5, label: HEAD, length: 0.07638284380610937, volume: 0.11226136058080129, height: 0.9175824175824178}
- {id: 6, label: ARM_A, length: 0.16780298984062236, volume: 0.07367571927937618,
  height: 0.7979591836734692}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
