id: syn-4221
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 600
nodes:
- {id: 0, label: LEG_B, length: 0.245829021996631, volume: 0.23495627202715055, height: 0.3029525032092426}
- {id: 1, label: ARM_B, length: 0.14128126458012696, volume: 0.10834094765696385,
  height: 0.7206477732793523}
- {id: 2, label: BODY, length: 0.0798894432850866, volume: 0.15520167080015665, height: 0.6644736842105263}
- {id: 3, label: LEG_A, length: 0.2301538461947309, volume: 0.20793630074402822, height: 0.2766217870257038}
- {id: 4, label: HEAD, length: 0.08545887647978456, volume: 0.13235869990862814, height: 0.8874269005847952}
- {id: 5, label: ARM_A, length: 0.21738754746364003, volume: 0.16120610886307274,
  height: 0.6823830409356726}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
