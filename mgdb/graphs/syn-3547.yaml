id: syn-3547
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2434478572002765, volume: 0.22313535051674763, height: 0.38121047877145436}
- {id: 1, label: HEAD_UPARM, length: 0.11554700051538394, volume: 0.20651226497322878,
  height: 0.7424242424242423}
- {id: 2, label: BODY_ARM, length: 0.0959249212224105, volume: 0.17967874486365337,
  height: 0.5702861952861953}
- {id: 3, label: LEG_A, length: 0.2995238528247856, volume: 0.2822189017556967, height: 0.22850297850297846}
- {id: 4, label: ARM_A, length: 0.2455563682371435, volume: 0.10845473789067366, height: 0.827190827190827}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
