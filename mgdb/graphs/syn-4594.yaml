id: syn-4594
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1725
nodes:
- {id: 0, label: ARM_A, length: 0.13790307133107535, volume: 0.12615067383459755,
  height: 0.6862745098039219}
- {id: 1, label: LEG_A, length: 0.28671123034209306, volume: 0.2698284115177848, height: 0.29662077596996245}
- {id: 2, label: LOWBODY, length: 0.024129209258476534, volume: 0.042197510862360996,
  height: 0.6568627450980392}
- {id: 3, label: LEG_B, length: 0.2933952790984886, volume: 0.25428971205537965, height: 0.2931985294117648}
- {id: 4, label: BODY, length: 0.016893562795681032, volume: 0.013844907577877605,
  height: 0.704248366013072}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.13285766565263796, volume: 0.22218130937476988,
  height: 0.8602941176470587}
- {id: 6, label: ARM_B, length: 0.10810998152154738, volume: 0.07150747477722955,
  height: 0.6715686274509804}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
