id: syn-4262
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 0
nodes:
- {id: 0, label: ARM_B, length: 0.1795883378661909, volume: 0.08755408500890811, height: 0.867020552606506}
- {id: 1, label: BODY_LEGS, length: 0.3391345868019535, volume: 0.1707813693051667,
  height: 0.14009869126796823}
- {id: 2, label: BODY, length: 0.015650471872847828, volume: 0.014634767116314583,
  height: 0.8115330520393811}
- {id: 3, label: HEAD, length: 0.08033129928547085, volume: 0.10740646474930006, height: 0.9171187462326703}
- {id: 4, label: BODY_LEGS, length: 0.19004942890123705, volume: 0.5103079664036649,
  height: 0.5569620253164556}
- {id: 5, label: ARM_A, length: 0.1952458752723, volume: 0.10931534741664545, height: 0.8528028933092222}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
