id: syn-2343
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.248736398130287, volume: 0.10748589724043299, height: 0.7027579162410622}
- {id: 1, label: BODY_LEGS, length: 0.3923913452530063, volume: 0.6549016618386949,
  height: 0.30533261993936156}
- {id: 2, label: HEAD, length: 0.12290692677345967, volume: 0.13294709559384052, height: 0.7690387016229713}
- {id: 3, label: ARM_A, length: 0.2359653298432472, volume: 0.10466534532703156, height: 0.8367041198501873}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
