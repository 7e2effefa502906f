id: syn-4446
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 270
nodes:
- {id: 0, label: LOWARM_A, length: 0.07059574945464406, volume: 0.038380846600024686,
  height: 0.46392694063926937}
- {id: 1, label: LEG_B, length: 0.2861417439775232, volume: 0.14253980007404665, height: 0.21545301610189851}
- {id: 2, label: BODY, length: 0.04760002231047042, volume: 0.06429717388621499, height: 0.5101108936725375}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.27045907502751937, volume: 0.5070961372331235,
  height: 0.7671232876712326}
- {id: 4, label: LEG_A, length: 0.325203409229843, volume: 0.24768604220659018, height: 0.25538160469667315}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
