id: syn-2838
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together+squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
  left_arm_pose: squat
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03631923104471467, volume: 0.0022757835936691837,
  height: 0.6265822784810127}
- {id: 1, label: UNLABELED, length: 0.021590794910294985, volume: 0.0009310023792283025,
  height: 0.6392405063291139}
- {id: 2, label: ARM_B, length: 0.19887309106636963, volume: 0.08441088238336608,
  height: 0.7878655608904409}
- {id: 3, label: BODY, length: 0.01718317549015632, volume: 0.010241026171511328,
  height: 0.8087201125175809}
- {id: 4, label: HEAD, length: 0.0923144052721915, volume: 0.10582393710561705, height: 0.9113924050632911}
- {id: 5, label: BODY_LEGS, length: 0.41052675142841966, volume: 0.7080790317575256,
  height: 0.369292776623213}
- {id: 6, label: ARM_A, length: 0.22319255078785324, volume: 0.08823833660908244,
  height: 0.8598907917597417}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
