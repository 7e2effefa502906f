id: syn-1235
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1881365316507426, volume: 0.09589401649412178, height: 0.8711348551076576}
- {id: 1, label: BODY, length: 0.019630178995551285, volume: 0.027373223372521495,
  height: 0.7621283255086072}
- {id: 2, label: LEG_B, length: 0.2607323422049374, volume: 0.2419722758378663, height: 0.2622401073105297}
- {id: 3, label: LOWBODY, length: 0.08427619678092754, volume: 0.15485172837339883,
  height: 0.6415157612340712}
- {id: 4, label: HEAD_UPARM, length: 0.09275836771475347, volume: 0.1752061765221969,
  height: 0.8940727699530516}
- {id: 5, label: LEG_A, length: 0.2558561099455132, volume: 0.21793297069661346, height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.09861027270757435, volume: 0.08676960870328126,
  height: 0.7104851330203443}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
