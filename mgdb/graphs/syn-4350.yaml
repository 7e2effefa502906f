id: syn-4350
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 390
nodes:
- {id: 0, label: LEG_B, length: 0.26633576269848835, volume: 0.23613936927772128,
  height: 0.270035885167464}
- {id: 1, label: BODY, length: 0.08390440483156493, volume: 0.19506612410986776, height: 0.6513157894736842}
- {id: 2, label: UNLABELED, length: 0.01424743777886607, volume: 0.009664292980671415,
  height: 0.763157894736842}
- {id: 3, label: HEAD_UPARM, length: 0.10664240870842108, volume: 0.18769074262461852,
  height: 0.888157894736842}
- {id: 4, label: LOWARM_A, length: 0.06057057204001069, volume: 0.06485249237029501,
  height: 0.719736842105263}
- {id: 5, label: LEG_A, length: 0.2804557157168132, volume: 0.21935401831129195, height: 0.2712320574162679}
- {id: 6, label: ARM_A, length: 0.18784369822583574, volume: 0.08723296032553407,
  height: 0.6842105263157895}
edges:
- [0, 1]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
