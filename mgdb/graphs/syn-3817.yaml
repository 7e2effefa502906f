id: syn-3817
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2070
nodes:
- {id: 0, label: LOWARM_A, length: 0.11789211702413087, volume: 0.08639038437460873,
  height: 0.5466666666666667}
- {id: 1, label: LEG_B, length: 0.2240900889181176, volume: 0.12470264179291349, height: 0.22233918128654964}
- {id: 2, label: LEG_A, length: 0.03892937727967888, volume: 0.05584074120445724,
  height: 0.5193650793650794}
- {id: 3, label: BODY, length: 0.059423186357756216, volume: 0.10467008889445349,
  height: 0.6658585858585858}
- {id: 4, label: LOWBODY, length: 0.01519186289490389, volume: 0.01001627644923, height: 0.5748148148148148}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.12317549913567821, volume: 0.2612996118692876,
  height: 0.8666666666666667}
- {id: 6, label: LEG_A, length: 0.2974134469219268, volume: 0.256416677100288, height: 0.27472222222222226}
- {id: 7, label: ARM_A, length: 0.1238844214678077, volume: 0.10066357831476148, height: 0.6699999999999999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]
