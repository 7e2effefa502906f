id: syn-4366
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_B, length: 0.19182869958589208, volume: 0.12491926107738018,
  height: 0.16678622668579626}
- {id: 1, label: LEG_A, length: 0.18532959173986852, volume: 0.1114843043534427, height: 0.16202090592334495}
- {id: 2, label: BODY_LEGS, length: 0.1663789377081733, volume: 0.44968350342333024,
  height: 0.5548780487804877}
- {id: 3, label: ARM_A, length: 0.15679938765603932, volume: 0.07427980881023123,
  height: 0.8582317073170732}
- {id: 4, label: BODY, length: 0.024531905222976293, volume: 0.032424751324118324,
  height: 0.7682926829268293}
- {id: 5, label: HEAD, length: 0.06527339213903129, volume: 0.10308745640098177, height: 0.8536585365853658}
- {id: 6, label: ARM_B, length: 0.20985808594801922, volume: 0.10412091461051542,
  height: 0.8482783357245338}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
