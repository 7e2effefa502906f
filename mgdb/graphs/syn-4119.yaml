id: syn-4119
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1110
nodes:
- {id: 0, label: ARM_A, length: 0.13199485114794393, volume: 0.10394265232974911,
  height: 0.6091861402095083}
- {id: 1, label: LEG_B, length: 0.3242879848496525, volume: 0.23643554566802621, height: 0.2806044792346162}
- {id: 2, label: BODY, length: 0.030270507725616184, volume: 0.039302929180571, height: 0.5872146118721461}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.19836760623634725, volume: 0.37325423309850453,
  height: 0.8082191780821918}
- {id: 4, label: LEG_A, length: 0.3150790500404402, volume: 0.24706463972314918, height: 0.262610173091218}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
