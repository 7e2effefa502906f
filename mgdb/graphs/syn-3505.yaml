id: syn-3505
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.23579037364619032, volume: 0.25722939764544517,
  height: 0.25643076102892176}
- {id: 1, label: ARM_A, length: 0.2078143073608575, volume: 0.12641444736541319, height: 0.7526932084309135}
- {id: 2, label: BODY, length: 0.05917737383098914, volume: 0.1320150874385644, height: 0.6221101303068516}
- {id: 3, label: LEG_A, length: 0.24911507326092014, volume: 0.263630129157618, height: 0.26125422846734314}
- {id: 4, label: HEAD_UPARM, length: 0.24810287190104294, volume: 0.22071093839295922,
  height: 0.9256830601092896}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
