id: syn-0814
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19629022488276768, volume: 0.09950769875353514,
  height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.215957883313258, volume: 0.25034042107468313, height: 0.22482638888888887}
- {id: 2, label: BODY, length: 0.0708476349342114, volume: 0.16539226982298105, height: 0.5245535714285714}
- {id: 3, label: HEAD, length: 0.08784465534515562, volume: 0.11689535979888971, height: 0.7724609375}
- {id: 4, label: LOWARM_A, length: 0.030493033004142103, volume: 0.04116476380014664,
  height: 0.40364583333333326}
- {id: 5, label: ARM_A, length: 0.2035896621030677, volume: 0.13658740965748403, height: 0.5942540322580645}
- {id: 6, label: LEG_A, length: 0.19497690641739754, volume: 0.19011207709228028,
  height: 0.21415441176470587}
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
- [4, 5]
- [4, 6]
- [5, 6]
