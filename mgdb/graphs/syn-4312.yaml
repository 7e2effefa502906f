id: syn-4312
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.14476350121444678, volume: 0.07669387226324653,
  height: 0.7113970588235295}
- {id: 1, label: BODY_LEGS, length: 0.18223917330300932, volume: 0.4196139396294857,
  height: 0.603122730573711}
- {id: 2, label: LEG_A, length: 0.19840225327451383, volume: 0.11219069827697889,
  height: 0.20669934640522877}
- {id: 3, label: BODY, length: 0.020294881727219397, volume: 0.01645290840782485,
  height: 0.8218954248366014}
- {id: 4, label: HEAD, length: 0.08609940766274589, volume: 0.1361575333592434, height: 0.9191176470588236}
- {id: 5, label: LEG_B, length: 0.19158768834959458, volume: 0.12035237725093924,
  height: 0.18642769607843143}
- {id: 6, label: ARM_B, length: 0.1766130944684702, volume: 0.11853867081228138, height: 0.6588598402323892}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
