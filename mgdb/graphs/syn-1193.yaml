id: syn-1193
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.24927389831832297, volume: 0.10774829147066654,
  height: 0.7424657534246575}
- {id: 1, label: BODY_LEGS, length: 0.384331782158246, volume: 0.6528800923049614,
  height: 0.3701033405431386}
- {id: 2, label: UNLABELED, length: 0.01959737720578782, volume: 0.006035324398686429,
  height: 0.7671232876712328}
- {id: 3, label: HEAD, length: 0.11970046486041211, volume: 0.12647554806070826, height: 0.8904109589041096}
- {id: 4, label: ARM_A, length: 0.22709647745723102, volume: 0.10686074376497737,
  height: 0.8595890410958905}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
