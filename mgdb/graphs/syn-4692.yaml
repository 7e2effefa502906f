id: syn-4692
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_B, length: 0.15864412711830747, volume: 0.1093268334647645, height: 0.7753164556962026}
- {id: 1, label: UNLABELED, length: 0.015717908882834364, volume: 0.005950247329557674,
  height: 0.759493670886076}
- {id: 2, label: BODY_LEGS, length: 0.25531864997387155, volume: 0.4542261093985232,
  height: 0.5124361536753277}
- {id: 3, label: BODY_LEGS, length: 0.2830394498416918, volume: 0.16825578894544413,
  height: 0.13619860661367875}
- {id: 4, label: HEAD_UPARM, length: 0.12110621197202642, volume: 0.17714531507634956,
  height: 0.8860759493670887}
- {id: 5, label: ARM_A, length: 0.16617365221126842, volume: 0.08509570578536095,
  height: 0.6591654946085326}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
