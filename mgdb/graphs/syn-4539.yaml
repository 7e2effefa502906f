id: syn-4539
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.18618854787605302, volume: 0.10182673177789836,
  height: 0.8402777777777778}
- {id: 1, label: BODY, length: 0.08753285624329962, volume: 0.21694700669198771, height: 0.5883333333333334}
- {id: 2, label: HEAD, length: 0.09766915892371097, volume: 0.13619099294628323, height: 0.8055555555555556}
- {id: 3, label: LEG_A, length: 0.21833561627179202, volume: 0.21767046482184843,
  height: 0.28645833333333326}
- {id: 4, label: ARM_B, length: 0.179406773899815, volume: 0.09558690540784952, height: 0.7441666666666666}
- {id: 5, label: LEG_B, length: 0.23086704678532932, volume: 0.23177789835413276,
  height: 0.24999999999999997}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
