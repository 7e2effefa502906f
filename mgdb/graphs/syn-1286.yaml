id: syn-1286
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2657948340576007, volume: 0.12068062827225132, height: 0.7746031746031747}
- {id: 1, label: BODY_LEGS, length: 0.41385684324401056, volume: 0.6633507853403141,
  height: 0.39326765188834156}
- {id: 2, label: HEAD_UPARM, length: 0.3203483226983888, volume: 0.21596858638743455,
  height: 0.9522588522588524}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
