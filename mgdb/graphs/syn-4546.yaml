id: syn-4546
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_B, length: 0.2233881619166561, volume: 0.2428672067629447, height: 0.2857142857142858}
- {id: 1, label: BODY, length: 0.08840122207675069, volume: 0.18686157097569567, height: 0.6504464285714285}
- {id: 2, label: LEG_A, length: 0.22957330714754567, volume: 0.2368791828108489, height: 0.2646258503401361}
- {id: 3, label: ARM_B, length: 0.18249542577654107, volume: 0.10936949630151463,
  height: 0.7716589861751153}
- {id: 4, label: HEAD, length: 0.08757815271901283, volume: 0.12477985206058473, height: 0.8852941176470589}
- {id: 5, label: ARM_A, length: 0.18856373036349364, volume: 0.09924269108841141,
  height: 0.7876050420168067}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
