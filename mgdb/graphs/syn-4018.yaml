id: syn-4018
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 810
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4582949961054985, volume: 0.6750598010827144,
  height: 0.4294079375406636}
- {id: 1, label: ARM_B, length: 0.2043550925012905, volume: 0.09870326073272062, height: 0.7112068965517242}
- {id: 2, label: BODY, length: 0.04090297311215202, volume: 0.02996348986529019, height: 0.8689655172413792}
- {id: 3, label: ARM_A, length: 0.20846503243260892, volume: 0.0876243233035377, height: 0.7115384615384616}
- {id: 4, label: HEAD, length: 0.08798190584845005, volume: 0.10864912501573712, height: 0.9435736677115988}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
