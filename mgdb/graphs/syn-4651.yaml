id: syn-4651
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 825
nodes:
- {id: 0, label: LEG_A, length: 0.22316186057441148, volume: 0.2326701896176562, height: 0.2824527071102414}
- {id: 1, label: ARM_A, length: 0.20138877016410492, volume: 0.11384830587503884,
  height: 0.8390410958904109}
- {id: 2, label: LEG_B, length: 0.21762397252669016, volume: 0.23430214485545536,
  height: 0.28034405861739403}
- {id: 3, label: LOWBODY, length: 0.07613879489964749, volume: 0.18557662418402238,
  height: 0.6575342465753424}
- {id: 4, label: BODY, length: 0.026542428797608555, volume: 0.027976375505129002,
  height: 0.7876712328767123}
- {id: 5, label: HEAD, length: 0.06923270479902038, volume: 0.11431457880012434, height: 0.9109589041095889}
- {id: 6, label: ARM_B, length: 0.18591146823851698, volume: 0.09131178116257382,
  height: 0.8462709284627091}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
