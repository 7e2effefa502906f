id: syn-4609
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2445
nodes:
- {id: 0, label: LEG_B, length: 0.29028638729377193, volume: 0.13281893774814593,
  height: 0.19324356248523508}
- {id: 1, label: FULL, length: 0.4201316341221553, volume: 0.7351861562663871, height: 0.6986376880069296}
- {id: 2, label: LEG_A, length: 0.28958197858407275, volume: 0.1319949059854671, height: 0.1994645247657296}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
