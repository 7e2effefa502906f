id: syn-4243
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 180
nodes:
- {id: 0, label: LEG_B, length: 0.21780339884625988, volume: 0.22525597269624573,
  height: 0.613888888888889}
- {id: 1, label: ARM_B, length: 0.19764585399615103, volume: 0.11538461538461538,
  height: 0.7901620370370369}
- {id: 2, label: BODY, length: 0.0879641372543707, volume: 0.21895510632711995, height: 0.6757352941176471}
- {id: 3, label: LEG_A, length: 0.25004104014397205, volume: 0.22893147807823575,
  height: 0.2643707482993197}
- {id: 4, label: HEAD, length: 0.07712380538560654, volume: 0.11906012076660541, height: 0.9052083333333333}
- {id: 5, label: ARM_A, length: 0.16942176437363976, volume: 0.09241270674717773,
  height: 0.8669444444444443}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
