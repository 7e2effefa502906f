id: syn-4422
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2280
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2280
nodes:
- {id: 0, label: LEG_A, length: 0.21983328902991195, volume: 0.1559361318568117, height: 0.21420940170940167}
- {id: 1, label: BODY_LEGS, length: 0.14347093510884465, volume: 0.402137522534123,
  height: 0.6372126436781609}
- {id: 2, label: ARM_A, length: 0.14417502398166715, volume: 0.08704609837754311,
  height: 0.895}
- {id: 3, label: LEG_B, length: 0.2268376587053628, volume: 0.16198815348956988, height: 0.2148504273504273}
- {id: 4, label: BODY, length: 0.023532145304781402, volume: 0.019572495493175378,
  height: 0.8325}
- {id: 5, label: HEAD, length: 0.05068770549510718, volume: 0.08382693793458663, height: 0.9062500000000001}
- {id: 6, label: ARM_B, length: 0.19146324237432502, volume: 0.08949266031419004,
  height: 0.8109374999999999}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
