id: syn-1407
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1777400591268784, volume: 0.0923076923076923, height: 0.8738738738738739}
- {id: 1, label: LEG_B, length: 0.23843143744863352, volume: 0.26412525527569775,
  height: 0.2742448330683625}
- {id: 2, label: BODY, length: 0.0659696481356056, volume: 0.18720217835262082, height: 0.7036036036036036}
- {id: 3, label: HEAD, length: 0.14070007929878528, volume: 0.11776718856364873, height: 0.949869224062772}
- {id: 4, label: LEG_A, length: 0.19682384519811824, volume: 0.247787610619469, height: 0.49406723796967705}
- {id: 5, label: ARM_A, length: 0.180334930791979, volume: 0.09081007488087132, height: 0.8742492492492494}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
