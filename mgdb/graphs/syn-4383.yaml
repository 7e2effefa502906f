id: syn-4383
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1380
nodes:
- {id: 0, label: LEG_A, length: 0.2391780410317953, volume: 0.24280551465667244, height: 0.2861169837914022}
- {id: 1, label: LEG_B, length: 0.24729559372458326, volume: 0.2503011645027439, height: 0.26821789321789324}
- {id: 2, label: BODY, length: 0.08800166578195032, volume: 0.19622540489894258, height: 0.6691017316017315}
- {id: 3, label: ARM_A, length: 0.16202615654403124, volume: 0.0967741935483871, height: 0.802077922077922}
- {id: 4, label: HEAD, length: 0.09015527226931794, volume: 0.11537946727345735, height: 0.8953399541634834}
- {id: 5, label: ARM_B, length: 0.17334327064832203, volume: 0.09851425511979653,
  height: 0.7888563049853372}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
