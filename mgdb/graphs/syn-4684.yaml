id: syn-4684
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 645
nodes:
- {id: 0, label: UNLABELED, length: 0.03396238354540572, volume: 0.002321054207846661,
  height: 0.9805555555555554}
- {id: 1, label: ARM_B, length: 0.1664689577571639, volume: 0.09553758610362384, height: 0.8626262626262627}
- {id: 2, label: ARM_A, length: 0.1783911450302733, volume: 0.09583707696915245, height: 0.8771428571428571}
- {id: 3, label: BODY, length: 0.0887273581015195, volume: 0.25112309074573225, height: 0.6506578947368421}
- {id: 4, label: HEAD, length: 0.0857976156944447, volume: 0.13035339922132375, height: 0.8930555555555555}
- {id: 5, label: LEG_B, length: 0.2280293865806845, volume: 0.20560047918538485, height: 0.24661458333333333}
- {id: 6, label: LEG_A, length: 0.2186231532905085, volume: 0.2192273135669362, height: 0.2530612244897959}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
