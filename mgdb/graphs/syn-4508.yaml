id: syn-4508
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1275
nodes:
- {id: 0, label: LEG_B, length: 0.26130783588582734, volume: 0.26077732518669383,
  height: 0.33504098360655743}
- {id: 1, label: ARM_A, length: 0.24639450682357636, volume: 0.09682620502376102,
  height: 0.8256830601092895}
- {id: 2, label: HEAD, length: 0.08095492900679163, volume: 0.12058723693143243, height: 0.8032786885245903}
- {id: 3, label: BODY_ARM, length: 0.11846479140249366, volume: 0.2686693822131704,
  height: 0.6147540983606558}
- {id: 4, label: LEG_A, length: 0.292877936881311, volume: 0.25313985064494227, height: 0.26183970856102}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
