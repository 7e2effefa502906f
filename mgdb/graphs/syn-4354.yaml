id: syn-4354
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_A, length: 0.22333234172828573, volume: 0.25402504472271914,
  height: 0.2628205128205128}
- {id: 1, label: LOWBODY, length: 0.07092468317314307, volume: 0.1651300399064263,
  height: 0.6089743589743589}
- {id: 2, label: LEG_B, length: 0.2584269402491963, volume: 0.24755745149305078, height: 0.23486088379705392}
- {id: 3, label: ARM_A, length: 0.18100335757677125, volume: 0.11242603550295859,
  height: 0.8158119658119656}
- {id: 4, label: BODY, length: 0.022928100969756577, volume: 0.02463189761937526,
  height: 0.7179487179487178}
- {id: 5, label: HEAD, length: 0.08148297538199961, volume: 0.125498830328884, height: 0.8397435897435898}
- {id: 6, label: ARM_B, length: 0.16190160092084754, volume: 0.07073070042658594,
  height: 0.8713200379867045}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
