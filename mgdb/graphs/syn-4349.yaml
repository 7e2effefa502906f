id: syn-4349
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_B, length: 0.13264612148739602, volume: 0.09134490800725577,
  height: 0.7426900584795321}
- {id: 1, label: LEG_B, length: 0.25835189453570057, volume: 0.2362010883648614, height: 0.27116704805491976}
- {id: 2, label: LOWBODY, length: 0.08529228033462148, volume: 0.19486913708214565,
  height: 0.6650219298245613}
- {id: 3, label: HEAD, length: 0.08239784994587827, volume: 0.1281420057009588, height: 0.9073099415204677}
- {id: 4, label: LEG_A, length: 0.24928265699005203, volume: 0.23412801243845557,
  height: 0.283791866028708}
- {id: 5, label: BODY, length: 0.020944506953299438, volume: 0.021637729981860587,
  height: 0.7894736842105263}
- {id: 6, label: ARM_A, length: 0.144392338728169, volume: 0.09277014770665977, height: 0.6569412662090006}
- {id: 7, label: UNLABELED, length: 0.026692351024883272, volume: 0.0009069707178025395,
  height: 0.5142543859649124}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [5, 6]
- [6, 7]
