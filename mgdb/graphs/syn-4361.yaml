id: syn-4361
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_A, length: 0.18752632027393296, volume: 0.10319049526097984,
  height: 0.7870813397129185}
- {id: 1, label: HEAD, length: 0.088930959965217, volume: 0.12468295287678548, height: 0.8947368421052632}
- {id: 2, label: LOWBODY, length: 0.06760862291046511, volume: 0.18742490989187024,
  height: 0.6704678362573099}
- {id: 3, label: BODY, length: 0.011923537358725811, volume: 0.017487651848885327,
  height: 0.7763157894736842}
- {id: 4, label: ARM_B, length: 0.16182946622436212, volume: 0.08503537578427446,
  height: 0.8560855263157895}
- {id: 5, label: LEG_A, length: 0.22725518200011477, volume: 0.22947537044453345,
  height: 0.27183447749809286}
- {id: 6, label: LEG_B, length: 0.2549259112671823, volume: 0.25270324389267124, height: 0.25465449337629786}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
