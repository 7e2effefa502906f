id: syn-3056
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2005777262030479, volume: 0.10494052397285267, height: 0.708672086720867}
- {id: 1, label: HEAD, length: 0.10974226883320927, volume: 0.11960884477851566, height: 0.9017216642754663}
- {id: 2, label: BODY_LEGS, length: 0.430336989044191, volume: 0.6849594979201635,
  height: 0.37877684746996726}
- {id: 3, label: ARM_A, length: 0.25934301591955194, volume: 0.09049113332846823,
  height: 0.6781842818428184}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
