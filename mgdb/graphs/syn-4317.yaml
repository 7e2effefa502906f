id: syn-4317
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_A, length: 0.17496742955634037, volume: 0.09606705351386202,
  height: 0.17763440860215055}
- {id: 1, label: BODY_LEGS, length: 0.20683400761864218, volume: 0.47479045776918116,
  height: 0.5868686868686869}
- {id: 2, label: ARM_A, length: 0.14995167075937593, volume: 0.10070921985815602,
  height: 0.7191666666666667}
- {id: 3, label: LEG_B, length: 0.19541194765900927, volume: 0.10006447453255964,
  height: 0.17041666666666666}
- {id: 4, label: HEAD, length: 0.09409899894201898, volume: 0.13036750483558995, height: 0.9062222222222224}
- {id: 5, label: ARM_B, length: 0.1787359454646133, volume: 0.09800128949065119, height: 0.7448717948717949}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
