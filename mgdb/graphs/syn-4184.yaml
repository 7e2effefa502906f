id: syn-4184
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_A, length: 0.18899043567026913, volume: 0.11020729467331408,
  height: 0.6121848739495799}
- {id: 1, label: BODY, length: 0.08686447664067963, volume: 0.19299396483862502, height: 0.6714285714285714}
- {id: 2, label: UNLABELED, length: 0.012655628132326728, volume: 0.006691157176594069,
  height: 0.7857142857142858}
- {id: 3, label: HEAD, length: 0.08927753408625737, volume: 0.12004723169771712, height: 0.8999999999999999}
- {id: 4, label: ARM_B, length: 0.16891805054000095, volume: 0.0850170558908423, height: 0.7126984126984126}
- {id: 5, label: LEG_A, length: 0.21660476966438802, volume: 0.24849120965625818,
  height: 0.28571428571428575}
- {id: 6, label: LEG_B, length: 0.2366891052660783, volume: 0.23655208606664915, height: 0.45714285714285735}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
