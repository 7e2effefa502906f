id: syn-3947
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3180
nodes:
- {id: 0, label: LEG_A, length: 0.19385977221998138, volume: 0.11740731001840651,
  height: 0.20758928571428567}
- {id: 1, label: BODY_LEGS, length: 0.16448821970275307, volume: 0.4188798317118064,
  height: 0.6638621794871794}
- {id: 2, label: LEG_B, length: 0.17135781290862423, volume: 0.10005259006047858,
  height: 0.2678571428571429}
- {id: 3, label: BODY, length: 0.031546668328880145, volume: 0.04457007625558769,
  height: 0.8895833333333332}
- {id: 4, label: ARM_A, length: 0.18575353394262448, volume: 0.12279779121745989,
  height: 0.8017113095238096}
- {id: 5, label: ARM_B, length: 0.17201385089203128, volume: 0.08085721798580067,
  height: 0.8248922413793103}
- {id: 6, label: HEAD, length: 0.08098014200510548, volume: 0.11543518275046016, height: 0.9651442307692308}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
