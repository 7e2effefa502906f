id: syn-3858
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 510
nodes:
- {id: 0, label: BODY, length: 0.11547438649617042, volume: 0.32298555810500745, height: 0.6699921752738655}
- {id: 1, label: LEG_B, length: 0.22670746633131683, volume: 0.17505736266702657,
  height: 0.25581395348837205}
- {id: 2, label: LEG_A, length: 0.20708953076736974, volume: 0.17694695640437308,
  height: 0.354851330203443}
- {id: 3, label: ARM_A, length: 0.19155395658727908, volume: 0.10946146578485624,
  height: 0.7376760563380282}
- {id: 4, label: ARM_B, length: 0.16779358107339373, volume: 0.10217303279794843,
  height: 0.7904277516953573}
- {id: 5, label: HEAD, length: 0.0913810787444703, volume: 0.11337562424078823, height: 0.904460093896714}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
