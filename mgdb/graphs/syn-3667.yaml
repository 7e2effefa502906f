id: syn-3667
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.019616918793979927, volume: 0.0004841735762270774,
  height: 0.39583333333333326}
- {id: 1, label: UNLABELED, length: 0.020728901465723763, volume: 0.0007867820613690008,
  height: 0.39583333333333326}
- {id: 2, label: UNLABELED, length: 0.01468166950610581, volume: 0.0016340858197663862,
  height: 0.42777777777777776}
- {id: 3, label: UNLABELED, length: 0.025196982272061838, volume: 0.0008473037583973854,
  height: 0.428}
- {id: 4, label: ARM_B, length: 0.20157585817649484, volume: 0.11287296495793742,
  height: 0.5772727272727273}
- {id: 5, label: HEAD, length: 0.10029732827352957, volume: 0.12473521757550081, height: 0.7298039215686275}
- {id: 6, label: BODY_LEGS, length: 0.3316466882047533, volume: 0.6419536403800763,
  height: 0.2865151515151515}
- {id: 7, label: BODY, length: 0.020518823070935412, volume: 0.015372511045209708,
  height: 0.6266666666666667}
- {id: 8, label: ARM_A, length: 0.195550278224384, volume: 0.09774254070084125, height: 0.8048958333333334}
- {id: 9, label: UNLABELED, length: 0.019225279460027493, volume: 0.0011499122435393088,
  height: 0.96}
- {id: 10, label: UNLABELED, length: 0.026162291577487427, volume: 0.0019972160019366943,
  height: 0.9758333333333333}
- {id: 11, label: UNLABELED, length: 0.024798980974516396, volume: 0.0004236518791986927,
  height: 0.9941666666666666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
- [10, 11]
