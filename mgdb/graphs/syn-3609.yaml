id: syn-3609
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01541261718331443, volume: 0.00040441388872840717,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.019315292265951144, volume: 0.0008088277774568143,
  height: 0.9794520547945206}
- {id: 2, label: ARM_B, length: 0.1875746413133376, volume: 0.10664971979894852, height: 0.7645316549426138}
- {id: 3, label: LEG_B, length: 0.1997924961373807, volume: 0.25807383442139925, height: 0.21836268754076973}
- {id: 4, label: LOWBODY, length: 0.0599080201869168, volume: 0.06661274481483621,
  height: 0.4567966280295046}
- {id: 5, label: BODY, length: 0.052061019819768975, volume: 0.09399734242301692,
  height: 0.5210748155953635}
- {id: 6, label: HEAD, length: 0.08505760601048949, volume: 0.12744814836212376, height: 0.7527036770007208}
- {id: 7, label: LEG_A, length: 0.2025136971629567, volume: 0.2475590733144607, height: 0.2186888454011741}
- {id: 8, label: ARM_A, length: 0.17836460991988423, volume: 0.09844589519902941,
  height: 0.6674277016742772}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
