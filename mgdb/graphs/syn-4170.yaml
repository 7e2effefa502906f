id: syn-4170
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_A, length: 0.1599244456071573, volume: 0.10877278844977364, height: 0.6041666666666667}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.12805160082907152, volume: 0.19980423345160897,
  height: 0.8680555555555556}
- {id: 2, label: BODY_ARM, length: 0.12403702057167008, volume: 0.22696684204086626,
  height: 0.6319444444444444}
- {id: 3, label: LEG_A, length: 0.3262170015247689, volume: 0.2286797993392879, height: 0.24063307493540045}
- {id: 4, label: LEG_B, length: 0.26176993146733224, volume: 0.23577633671846324,
  height: 0.27777777777777785}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
