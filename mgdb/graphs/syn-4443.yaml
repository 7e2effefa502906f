id: syn-4443
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.18786664939244596, volume: 0.08685064935064936,
  height: 0.8220833333333332}
- {id: 1, label: HEAD, length: 0.08445545162428188, volume: 0.11823593073593074, height: 0.8991666666666666}
- {id: 2, label: BODY, length: 0.08784415857570677, volume: 0.22916666666666666, height: 0.667450980392157}
- {id: 3, label: LEG_B, length: 0.24513693174738352, volume: 0.24567099567099568,
  height: 0.27848484848484856}
- {id: 4, label: ARM_A, length: 0.1598415131758788, volume: 0.08658008658008659, height: 0.8302564102564102}
- {id: 5, label: LEG_A, length: 0.23485529548430317, volume: 0.233495670995671, height: 0.2866666666666666}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
