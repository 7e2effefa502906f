id: syn-3962
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3630
nodes:
- {id: 0, label: BODY_LEGS, length: 0.17941665908353072, volume: 0.48069804336329985,
  height: 0.4894957983193277}
- {id: 1, label: ARM_B, length: 0.19759068001781024, volume: 0.09558434690639873,
  height: 0.8333872010342599}
- {id: 2, label: HEAD, length: 0.09651028431305703, volume: 0.1192490745637229, height: 0.7902391725921138}
- {id: 3, label: ARM_A, length: 0.17727976760933406, volume: 0.10232681121099947,
  height: 0.8165227629513343}
- {id: 4, label: LEG_B, length: 0.16543452334642464, volume: 0.09769962982548916,
  height: 0.13519813519813523}
- {id: 5, label: LEG_A, length: 0.14322016005897129, volume: 0.10206240084611316,
  height: 0.18131868131868129}
- {id: 6, label: UNLABELED, length: 0.019375078638522017, volume: 0.0010576414595452142,
  height: 0.9423076923076923}
- {id: 7, label: UNLABELED, length: 0.021172846932350033, volume: 0.001322051824431518,
  height: 0.9725274725274725}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
