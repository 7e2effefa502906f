id: syn-3440
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22371466365444287, volume: 0.09887844801454987,
  height: 0.838095238095238}
- {id: 1, label: BODY_LEGS, length: 0.37578642558942826, volume: 0.65977568960291,
  height: 0.36619462599854763}
- {id: 2, label: HEAD, length: 0.15995929352981186, volume: 0.14392240072749318, height: 0.9211775878442546}
- {id: 3, label: ARM_A, length: 0.240539617226317, volume: 0.09742346165504699, height: 0.8353909465020575}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
