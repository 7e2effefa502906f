id: syn-4076
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.17626795895889033, volume: 0.11947540983606558,
  height: 0.6686769005847953}
- {id: 1, label: LEG_B, length: 0.29220473114483864, volume: 0.22977049180327871,
  height: 0.2686658506731946}
- {id: 2, label: BODY_ARM, length: 0.09111119949562713, volume: 0.19881967213114754,
  height: 0.6256265664160401}
- {id: 3, label: LEG_A, length: 0.2952214918706434, volume: 0.2358032786885246, height: 0.2410414333706606}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.14519461853000057, volume: 0.21613114754098364,
  height: 0.8616427432216905}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
