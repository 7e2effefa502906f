id: syn-4513
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2175
nodes:
- {id: 0, label: ARM_B, length: 0.15953553622675734, volume: 0.10928400137033233,
  height: 0.7605714285714286}
- {id: 1, label: LEG_B, length: 0.2550138454291214, volume: 0.2615621788283659, height: 0.2595238095238095}
- {id: 2, label: LOWBODY, length: 0.061864050798145186, volume: 0.13600548132922236,
  height: 0.55}
- {id: 3, label: BODY, length: 0.01587318035314439, volume: 0.010791366906474822,
  height: 0.6444444444444445}
- {id: 4, label: HEAD, length: 0.08890291601577986, volume: 0.1472250770811922, height: 0.7779761904761906}
- {id: 5, label: LEG_A, length: 0.24501820653235226, volume: 0.24811579307982187,
  height: 0.2710714285714286}
- {id: 6, label: ARM_A, length: 0.17379226464469955, volume: 0.08701610140459062,
  height: 0.8185374149659863}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
