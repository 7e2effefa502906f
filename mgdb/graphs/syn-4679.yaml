id: syn-4679
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 825
nodes:
- {id: 0, label: UNLABELED, length: 0.024951596420852686, volume: 0.0009508484493856057,
  height: 0.5205627705627704}
- {id: 1, label: ARM_A, length: 0.11413217180448168, volume: 0.10495904037448801,
  height: 0.640993265993266}
- {id: 2, label: BODY, length: 0.09463071302842506, volume: 0.16983616149795203, height: 0.6299377705627704}
- {id: 3, label: LEG_B, length: 0.2391489733157662, volume: 0.205163838502048, height: 0.24271940181031085}
- {id: 4, label: LEG_A, length: 0.25041358986682954, volume: 0.1984347571679345, height: 0.24330972058244782}
- {id: 5, label: ARM_B, length: 0.15902503649372599, volume: 0.09757167934464599,
  height: 0.7175324675324675}
- {id: 6, label: HEAD_BODY_UPARMS, length: 0.11769791906991878, volume: 0.22308367466354595,
  height: 0.875811688311688}
edges:
- [0, 1]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
