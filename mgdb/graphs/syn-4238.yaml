id: syn-4238
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.14386075551059438, volume: 0.08772399037175714,
  height: 0.7546296296296295}
- {id: 1, label: LEG_B, length: 0.24477059406398669, volume: 0.24872960684675044,
  height: 0.2475845410628018}
- {id: 2, label: BODY, length: 0.016729347343967027, volume: 0.014174913078363197,
  height: 0.7916666666666666}
- {id: 3, label: HEAD, length: 0.07424701427263769, volume: 0.11139342070072211, height: 0.9090608465608466}
- {id: 4, label: LEG_A, length: 0.25133860417744697, volume: 0.24792725327627707,
  height: 0.28150406504065045}
- {id: 5, label: LOWBODY, length: 0.07899988659319648, volume: 0.19189622893821875,
  height: 0.6603009259259258}
- {id: 6, label: ARM_A, length: 0.19005379803817085, volume: 0.0981545867879112, height: 0.8157108721624852}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
