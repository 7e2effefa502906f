id: syn-4209
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.17208434750683232, volume: 0.091796875, height: 0.8326230143355288}
- {id: 1, label: LEG_B, length: 0.20937683981723987, volume: 0.15494791666666669,
  height: 0.21196477376252656}
- {id: 2, label: BODY, length: 0.020159720602375836, volume: 0.025390625, height: 0.6732209737827715}
- {id: 3, label: HEAD, length: 0.06863205126569412, volume: 0.11796875, height: 0.7584269662921348}
- {id: 4, label: BODY_LEGS, length: 0.14694493639850692, volume: 0.3779947916666667,
  height: 0.5058954085171313}
- {id: 5, label: LEG_A, length: 0.1921878253166537, volume: 0.13255208333333335, height: 0.16982343499197433}
- {id: 6, label: ARM_A, length: 0.19061427909269735, volume: 0.09934895833333333,
  height: 0.8241970264442176}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
