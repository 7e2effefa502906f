id: syn-3191
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.21152661939399417, volume: 0.2289039767216295, height: 0.41249207355738743}
- {id: 1, label: ARM_B, length: 0.17012937739882814, volume: 0.10258897261807058,
  height: 0.7034589972794404}
- {id: 2, label: BODY, length: 0.08496807102291389, volume: 0.18421248974110274, height: 0.680722891566265}
- {id: 3, label: UNLABELED, length: 0.011944064607836563, volume: 0.004625830038051183,
  height: 0.7951807228915664}
- {id: 4, label: LEG_A, length: 0.2712818127051118, volume: 0.26068790569275535, height: 0.2733154841588576}
- {id: 5, label: HEAD, length: 0.08115219061561009, volume: 0.11870476758934567, height: 0.9036144578313253}
- {id: 6, label: ARM_A, length: 0.16899786425570548, volume: 0.10027605759904498,
  height: 0.77429718875502}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
