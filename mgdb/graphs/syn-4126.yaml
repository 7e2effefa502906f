id: syn-4126
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1110
nodes:
- {id: 0, label: UNLABELED, length: 0.024179922531688026, volume: 0.000368052999631947,
  height: 0.5}
- {id: 1, label: UNLABELED, length: 0.022170501216985904, volume: 0.0008587903324745429,
  height: 0.49177631578947373}
- {id: 2, label: ARM_B, length: 0.13549386842916258, volume: 0.08587903324745429,
  height: 0.6576086956521737}
- {id: 3, label: BODY, length: 0.04701311558433281, volume: 0.06747638326585695, height: 0.7664473684210527}
- {id: 4, label: HEAD_UPARM, length: 0.08498337396892801, volume: 0.1582627898417372,
  height: 0.9013157894736841}
- {id: 5, label: LEG_B, length: 0.21697986352218884, volume: 0.19212366580787632,
  height: 0.24342105263157895}
- {id: 6, label: LEG_A, length: 0.24635583018928747, volume: 0.1760520181572813, height: 0.2218045112781955}
- {id: 7, label: LOWBODY, length: 0.11965168903260999, volume: 0.2191142191142191,
  height: 0.6052631578947368}
- {id: 8, label: ARM_A, length: 0.10317183552481626, volume: 0.09986504723346828,
  height: 0.6345029239766081}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
