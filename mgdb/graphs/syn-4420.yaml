id: syn-4420
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c5
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2220
nodes:
- {id: 0, label: UNLABELED, length: 0.024638481695859776, volume: 0.001146788990825688,
  height: 0.9844155844155844}
- {id: 1, label: ARM_A, length: 0.1482743168173369, volume: 0.08944954128440366, height: 0.9129204129204129}
- {id: 2, label: UNLABELED, length: 0.023048081436636322, volume: 0.00063710499490316,
  height: 0.9209956709956709}
- {id: 3, label: LEG_A, length: 0.1950981742896974, volume: 0.15863914373088683, height: 0.21655844155844156}
- {id: 4, label: BODY_LEGS, length: 0.12274739877569857, volume: 0.34722222222222215,
  height: 0.6235497835497835}
- {id: 5, label: LEG_B, length: 0.18372899634579004, volume: 0.15507135575942912,
  height: 0.23481923481923483}
- {id: 6, label: LOWARM_A, length: 0.07717230593834298, volume: 0.018985728848114166,
  height: 0.8511488511488512}
- {id: 7, label: LOWBODY, length: 0.013436961821113605, volume: 0.011340468909276246,
  height: 0.8051948051948051}
- {id: 8, label: BODY, length: 0.023760834229068783, volume: 0.03860856269113149,
  height: 0.845887445887446}
- {id: 9, label: LOWBODY, length: 0.02710230029861977, volume: 0.024592252803261973,
  height: 0.78008658008658}
- {id: 10, label: UNLABELED, length: 0.02018788268722587, volume: 0.004204892966360855,
  height: 0.7857142857142857}
- {id: 11, label: HEAD, length: 0.04421604956590667, volume: 0.09136085626911312,
  height: 0.9285714285714285}
- {id: 12, label: ARM_B, length: 0.05886532081141393, volume: 0.05109582059123342,
  height: 0.8405483405483406}
- {id: 13, label: UNLABELED, length: 0.020187882687225885, volume: 0.0044597349643221195,
  height: 0.7727272727272727}
- {id: 14, label: UNLABELED, length: 0.017535012600063387, volume: 0.0031855249745157996,
  height: 0.7864357864357864}
edges:
- [0, 1]
- [1, 7]
- [1, 8]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [4, 9]
- [6, 12]
- [6, 14]
- [7, 8]
- [7, 9]
- [8, 11]
- [8, 12]
- [9, 10]
- [9, 13]
- [9, 14]
- [10, 13]
- [10, 14]
- [11, 12]
- [12, 14]
- [13, 14]
