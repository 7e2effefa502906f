id: syn-2951
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18633420173050505, volume: 0.09725467289719628,
  height: 0.6944045911047346}
- {id: 1, label: HEAD, length: 0.09053138723081501, volume: 0.12229848130841123, height: 0.9021999043519848}
- {id: 2, label: LOWBODY, length: 0.07421982460333384, volume: 0.1810747663551402,
  height: 0.6707317073170731}
- {id: 3, label: BODY, length: 0.013928374654732947, volume: 0.01080607476635514,
  height: 0.7831978319783198}
- {id: 4, label: LEG_B, length: 0.22845291589526107, volume: 0.22948306074766356,
  height: 0.2751219512195122}
- {id: 5, label: ARM_A, length: 0.14381394596165217, volume: 0.10426401869158879,
  height: 0.7950542005420054}
- {id: 6, label: LEG_A, length: 0.26271934992369994, volume: 0.25481892523364486,
  height: 0.27853658536585374}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
