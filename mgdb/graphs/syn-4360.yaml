id: syn-4360
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_A, length: 0.18243455626408608, volume: 0.09934483219681776,
  height: 0.803453947368421}
- {id: 1, label: LOWBODY, length: 0.07697926470126323, volume: 0.2117930204572804,
  height: 0.6578947368421053}
- {id: 2, label: HEAD, length: 0.08218118216646779, volume: 0.11645941970851718, height: 0.8947368421052632}
- {id: 3, label: ARM_B, length: 0.16803914967338637, volume: 0.0914560770156438, height: 0.8351151315789475}
- {id: 4, label: LEG_A, length: 0.22991900498812987, volume: 0.22315817622676828,
  height: 0.26461988304093564}
- {id: 5, label: BODY, length: 0.014501352546891597, volume: 0.016446048937023665,
  height: 0.7763157894736842}
- {id: 6, label: LEG_B, length: 0.24594548965977517, volume: 0.24134242545794893,
  height: 0.2705592105263158}
edges:
- [0, 1]
- [0, 5]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
