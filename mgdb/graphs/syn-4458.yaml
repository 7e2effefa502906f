id: syn-4458
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.14750119000408496, volume: 0.10425396825396827,
  height: 0.592972972972973}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11739150267070383, volume: 0.19746031746031747,
  height: 0.8709459459459461}
- {id: 2, label: LEG_B, length: 0.25673450211565674, volume: 0.23644444444444448,
  height: 0.2710035617012361}
- {id: 3, label: BODY, length: 0.07226540660004062, volume: 0.125968253968254, height: 0.6422672672672673}
- {id: 4, label: ARM_A, length: 0.13814391117511193, volume: 0.10679365079365082,
  height: 0.6486486486486487}
- {id: 5, label: LEG_A, length: 0.26796348743440207, volume: 0.2290793650793651, height: 0.26059037761165416}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
