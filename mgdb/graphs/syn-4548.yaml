id: syn-4548
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.19438796277755943, volume: 0.10812240938354353,
  height: 0.8585896474118528}
- {id: 1, label: BODY_LEGS, length: 0.11889269579923874, volume: 0.32754211129729255,
  height: 0.5752290345313602}
- {id: 2, label: UNLABELED, length: 0.015136473051696254, volume: 0.0052032807125848846,
  height: 0.7093023255813954}
- {id: 3, label: HEAD, length: 0.07917994059912814, volume: 0.12540788429314756, height: 0.8081395348837209}
- {id: 4, label: LEG_A, length: 0.19327578662769013, volume: 0.17020901314048859,
  height: 0.2668362403100775}
- {id: 5, label: LEG_B, length: 0.21221168424165487, volume: 0.16606402681012436,
  height: 0.22102961637845356}
- {id: 6, label: ARM_B, length: 0.1869154569030325, volume: 0.09745127436281859, height: 0.7681258549931602}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
