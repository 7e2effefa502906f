id: syn-3564
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20968286420328822, volume: 0.11339258351210542,
  height: 0.7818027210884353}
- {id: 1, label: LEG_B, length: 0.20015235711981377, volume: 0.22237205026049647,
  height: 0.3875121477162293}
- {id: 2, label: LOWBODY, length: 0.07041971440345672, volume: 0.159975482684646,
  height: 0.5667517006802721}
- {id: 3, label: LEG_A, length: 0.24257138523638644, volume: 0.2723260802942078, height: 0.23076923076923067}
- {id: 4, label: BODY, length: 0.015126900093776036, volume: 0.013300643579528041,
  height: 0.663265306122449}
- {id: 5, label: HEAD, length: 0.08233080416727331, volume: 0.12473184186331597, height: 0.764905962384954}
- {id: 6, label: ARM_A, length: 0.17971597477600554, volume: 0.09390131780570027,
  height: 0.845578231292517}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
