id: syn-3766
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.14691354112948832, volume: 0.1012853470437018, height: 0.6353484216795712}
- {id: 1, label: LEG_B, length: 0.2622933999782883, volume: 0.2519280205655527, height: 0.25729600952948173}
- {id: 2, label: HEAD, length: 0.09680606550399472, volume: 0.14562982005141387, height: 0.8894037066881546}
- {id: 3, label: BODY, length: 0.07978453213841687, volume: 0.1582262210796915, height: 0.6582191780821918}
- {id: 4, label: LEG_A, length: 0.2584588336069339, volume: 0.24138817480719796, height: 0.2564026206075044}
- {id: 5, label: ARM_A, length: 0.15574362764287775, volume: 0.10154241645244216,
  height: 0.6804060665362037}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
