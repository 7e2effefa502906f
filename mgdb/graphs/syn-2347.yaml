id: syn-2347
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11790128085380895, volume: 0.19562670831706364,
  height: 0.7720164609053497}
- {id: 1, label: LEG_B, length: 0.26183258825426126, volume: 0.24529480671612652,
  height: 0.40555555555555545}
- {id: 2, label: BODY_ARM, length: 0.09874083749802008, volume: 0.1936743459586099,
  height: 0.5837962962962963}
- {id: 3, label: LEG_A, length: 0.29998506202559183, volume: 0.2582584927762593, height: 0.23958333333333334}
- {id: 4, label: ARM_A, length: 0.22154023136831805, volume: 0.10714564623194064,
  height: 0.8387654320987653}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
