id: syn-4286
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.15742988416573825, volume: 0.09452411994784878,
  height: 0.8325333333333332}
- {id: 1, label: BODY, length: 0.020310297773739897, volume: 0.01577574967405476,
  height: 0.8188888888888889}
- {id: 2, label: HEAD, length: 0.07528044517728082, volume: 0.11134289439374186, height: 0.92}
- {id: 3, label: BODY_LEGS, length: 0.1392411140538425, volume: 0.37861799217731423,
  height: 0.6203418803418802}
- {id: 4, label: LEG_B, length: 0.21830207681785338, volume: 0.14654498044328554,
  height: 0.22037037037037036}
- {id: 5, label: LEG_A, length: 0.22105035833952352, volume: 0.14850065189048242,
  height: 0.21513513513513516}
- {id: 6, label: ARM_A, length: 0.1683858236720218, volume: 0.1046936114732725, height: 0.7128888888888888}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
