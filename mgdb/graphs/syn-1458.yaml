id: syn-1458
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.28720385286537614, volume: 0.254040404040404, height: 0.23522683949675943}
- {id: 1, label: ARM_A, length: 0.20481121876687572, volume: 0.09873737373737373,
  height: 0.6836672738312081}
- {id: 2, label: BODY_ARM, length: 0.10606260670076925, volume: 0.227020202020202,
  height: 0.5901639344262295}
- {id: 3, label: LEG_A, length: 0.28748057840969027, volume: 0.25366161616161614,
  height: 0.23145979703356753}
- {id: 4, label: HEAD_UPARM, length: 0.11444174325728869, volume: 0.16654040404040404,
  height: 0.8606557377049181}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
