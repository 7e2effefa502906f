id: syn-2856
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19993082067601964, volume: 0.08575536612919792,
  height: 0.7733792312105565}
- {id: 1, label: BODY_LEGS, length: 0.40705440214492905, volume: 0.6977508472835576,
  height: 0.35748877864398765}
- {id: 2, label: BODY, length: 0.02935891063278854, volume: 0.0232104344253877, height: 0.7891566265060241}
- {id: 3, label: HEAD, length: 0.09712231319507034, volume: 0.10239293416863512, height: 0.909136546184739}
- {id: 4, label: ARM_A, length: 0.26653355335119233, volume: 0.09089041799322174,
  height: 0.8698383276696531}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
