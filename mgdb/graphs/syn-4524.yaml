id: syn-4524
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1095
nodes:
- {id: 0, label: LEG_A, length: 0.11727413524879882, volume: 0.0877527992361774, height: 0.49821428571428567}
- {id: 1, label: LEG_B, length: 0.26940139702784166, volume: 0.19937505424876312,
  height: 0.25787545787545785}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.2251067618874006, volume: 0.4426699071261175,
  height: 0.7781250000000001}
- {id: 3, label: LEG_A, length: 0.28009845712538894, volume: 0.1825362381737696, height: 0.2571428571428572}
- {id: 4, label: UNLABELED, length: 0.02062933030336235, volume: 0.00729103376443017,
  height: 0.5285714285714287}
- {id: 5, label: LEG_B, length: 0.08748991840720752, volume: 0.08037496745074212,
  height: 0.4956043956043957}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
