id: syn-4660
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.18918733375548913, volume: 0.11704063068526381,
  height: 0.7917917917917917}
- {id: 1, label: BODY_LEGS, length: 0.13505197663314142, volume: 0.36317465130382054,
  height: 0.5987654320987654}
- {id: 2, label: BODY, length: 0.015508794269001345, volume: 0.013720436628259553,
  height: 0.7839506172839507}
- {id: 3, label: HEAD, length: 0.07617062798440204, volume: 0.11317465130382051, height: 0.9012345679012346}
- {id: 4, label: LEG_B, length: 0.20026852693034072, volume: 0.15342631898120074,
  height: 0.2102102102102102}
- {id: 5, label: ARM_A, length: 0.19362870724660275, volume: 0.09483020012128564,
  height: 0.9103313840155942}
- {id: 6, label: LEG_A, length: 0.19018403318102264, volume: 0.14463311097634932,
  height: 0.2400145243282498}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
