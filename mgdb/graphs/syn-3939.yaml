id: syn-3939
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3060
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3060
nodes:
- {id: 0, label: LEG_B, length: 0.25597633165048006, volume: 0.2394636015325671, height: 0.37462006079027355}
- {id: 1, label: LEG_A, length: 0.23240532958633695, volume: 0.23678160919540234,
  height: 0.47586872586872603}
- {id: 2, label: BODY, length: 0.07415430618790624, volume: 0.14968071519795662, height: 0.8211309523809524}
- {id: 3, label: ARM_B, length: 0.17228174204480717, volume: 0.11340996168582376,
  height: 0.8094135802469137}
- {id: 4, label: ARM_A, length: 0.18166241235773917, volume: 0.10766283524904216,
  height: 0.8098426870748299}
- {id: 5, label: HEAD, length: 0.08351987817273052, volume: 0.15300127713920822, height: 0.9857568027210885}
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
