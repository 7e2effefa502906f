id: syn-3865
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 810
nodes:
- {id: 0, label: LEG_B, length: 0.23717284048637613, volume: 0.23735457764289328,
  height: 0.34971478718736276}
- {id: 1, label: LEG_A, length: 0.24860281775288515, volume: 0.2426656550328781, height: 0.3270440251572325}
- {id: 2, label: BODY, length: 0.07489068860581442, volume: 0.19107233181588262, height: 0.808055152394775}
- {id: 3, label: ARM_B, length: 0.1719623739921096, volume: 0.1004046535154274, height: 0.7239752765126871}
- {id: 4, label: ARM_A, length: 0.17369558880886593, volume: 0.0981284774911482, height: 0.7296159029649595}
- {id: 5, label: HEAD, length: 0.09367569035394885, volume: 0.13037430450177037, height: 0.9264705882352939}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
