id: syn-4219
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 540
nodes:
- {id: 0, label: UNLABELED, length: 0.02743580384963866, volume: 0.001192526831853717,
  height: 0.5297297297297298}
- {id: 1, label: ARM_B, length: 0.16646745711107153, volume: 0.10785742679210283,
  height: 0.7022022022022021}
- {id: 2, label: ARM_A, length: 0.17786903779090785, volume: 0.09473963164171195,
  height: 0.6929170549860205}
- {id: 3, label: BODY, length: 0.09036327920758688, volume: 0.21624486550947397, height: 0.6489136195018549}
- {id: 4, label: HEAD, length: 0.08856899108054979, volume: 0.11567510268981053, height: 0.8910969793322733}
- {id: 5, label: LEG_B, length: 0.2146679879124105, volume: 0.2381078574267921, height: 0.27005053834322124}
- {id: 6, label: LEG_A, length: 0.2346274430478349, volume: 0.22618258910825495, height: 0.2578554163920017}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
