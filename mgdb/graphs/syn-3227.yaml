id: syn-3227
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16776948400600633, volume: 0.10012351397251813,
  height: 0.7942394578313253}
- {id: 1, label: BODY, length: 0.07112642439319589, volume: 0.17430909371622663, height: 0.6818524096385542}
- {id: 2, label: LEG_B, length: 0.251630476367678, volume: 0.2666357881735371, height: 0.2739848282016956}
- {id: 3, label: HEAD, length: 0.08169823776971573, volume: 0.12042612320518757, height: 0.9025513819985826}
- {id: 4, label: LEG_A, length: 0.21455991983257325, volume: 0.2369152385363594, height: 0.46778418019905704}
- {id: 5, label: ARM_A, length: 0.16069327144015344, volume: 0.09788482322062682,
  height: 0.8750485814224642}
- {id: 6, label: UNLABELED, length: 0.019439122147710996, volume: 0.0010807472595337345,
  height: 0.9156626506024097}
- {id: 7, label: UNLABELED, length: 0.03308306404296642, volume: 0.0026246719160104987,
  height: 0.9173838209982789}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
