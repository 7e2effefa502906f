id: syn-4226
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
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
- {id: 0, label: LEG_A, length: 0.17771159215612245, volume: 0.10735997930410036,
  height: 0.18349392542940932}
- {id: 1, label: BODY_LEGS, length: 0.17697711323042953, volume: 0.47238390893804166,
  height: 0.5785308441558441}
- {id: 2, label: LEG_B, length: 0.18122646356907463, volume: 0.11667313413529944,
  height: 0.17694805194805197}
- {id: 3, label: HEAD, length: 0.08484399628612706, volume: 0.10994696675721123, height: 0.9077922077922077}
- {id: 4, label: ARM_B, length: 0.18085048384430932, volume: 0.09597723451041262,
  height: 0.7465034965034966}
- {id: 5, label: ARM_A, length: 0.19839035091393686, volume: 0.09765877635493467,
  height: 0.7305194805194803}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
