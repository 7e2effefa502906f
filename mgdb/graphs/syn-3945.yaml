id: syn-3945
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3120
nodes:
- {id: 0, label: BODY_LEGS, length: 0.11525794322081279, volume: 0.3044441548286198,
  height: 0.7483552631578947}
- {id: 1, label: LEG_A, length: 0.228435585954347, volume: 0.17098918284895084, height: 0.2976371951219512}
- {id: 2, label: LEG_B, length: 0.1945635370238211, volume: 0.1524827316564577, height: 0.3773674242424242}
- {id: 3, label: BODY, length: 0.023148285271540076, volume: 0.032060471784178285,
  height: 0.8984374999999999}
- {id: 4, label: ARM_A, length: 0.1924953157924103, volume: 0.1350188974325557, height: 0.8182291666666666}
- {id: 5, label: ARM_B, length: 0.16253510311089636, volume: 0.08614622702984491,
  height: 0.8694196428571428}
- {id: 6, label: HEAD, length: 0.08356422962617233, volume: 0.11885833441939267, height: 0.9739583333333335}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
