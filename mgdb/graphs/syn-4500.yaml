id: syn-4500
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4335
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4335
nodes:
- {id: 0, label: LEG_A, length: 0.29370636925727445, volume: 0.26144536046307665,
  height: 0.26561154177433244}
- {id: 1, label: BODY_ARM, length: 0.13064135128081697, volume: 0.25942817049640415,
  height: 0.686985596707819}
- {id: 2, label: LEG_B, length: 0.2725570219279504, volume: 0.22013681810208735, height: 0.299098440545809}
- {id: 3, label: HEAD_UPARM, length: 0.10444959915218907, volume: 0.15900719172075076,
  height: 0.9027777777777778}
- {id: 4, label: ARM_A, length: 0.16322640118075182, volume: 0.0987546044553587, height: 0.7083333333333334}
- {id: 5, label: UNLABELED, length: 0.035419257201017344, volume: 0.0012278547623223994,
  height: 0.5861111111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
