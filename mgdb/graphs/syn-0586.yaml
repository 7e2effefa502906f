id: syn-0586
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.32097887686045135, volume: 0.2516114440800633, height: 0.263285728164772}
- {id: 1, label: BODY_ARM, length: 0.09138250410447296, volume: 0.20671717742847448,
  height: 0.6843226788432267}
- {id: 2, label: HEAD_UPARM, length: 0.10531903146954193, volume: 0.1851181725658713,
  height: 0.8904109589041096}
- {id: 3, label: LEG_A, length: 0.2699396433646659, volume: 0.2488974329978514, height: 0.45353881278538805}
- {id: 4, label: ARM_A, length: 0.21237994420086784, volume: 0.10765577292773945,
  height: 0.8480697384806974}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
