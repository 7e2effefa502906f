id: syn-3827
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2310
nodes:
- {id: 0, label: LEG_B, length: 0.19678789187438475, volume: 0.09321382842509603,
  height: 0.16153846153846146}
- {id: 1, label: ARM_B, length: 0.13598785992319012, volume: 0.09769526248399488,
  height: 0.7223346828609986}
- {id: 2, label: BODY_LEGS, length: 0.1972780437670277, volume: 0.44225352112676053,
  height: 0.5578808446455504}
- {id: 3, label: HEAD, length: 0.10418353113686431, volume: 0.1669654289372599, height: 0.8906695156695155}
- {id: 4, label: LEG_A, length: 0.2023357087005659, volume: 0.10166453265044813, height: 0.15144230769230768}
- {id: 5, label: ARM_A, length: 0.16342696459796716, volume: 0.09820742637644045,
  height: 0.7109810479375694}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
