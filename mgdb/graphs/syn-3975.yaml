id: syn-3975
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4020
nodes:
- {id: 0, label: HEAD, length: 0.07380926534612887, volume: 0.1103448275862069, height: 0.7384615384615384}
- {id: 1, label: ARM_B, length: 0.17202125537381865, volume: 0.07749216300940438,
  height: 0.816}
- {id: 2, label: BODY, length: 0.018175918467513957, volume: 0.012789968652037617,
  height: 0.6290598290598289}
- {id: 3, label: ARM_A, length: 0.17983013817503016, volume: 0.09805642633228841,
  height: 0.7775878442545108}
- {id: 4, label: BODY_LEGS, length: 0.18050357368230455, volume: 0.47172413793103446,
  height: 0.4152014652014653}
- {id: 5, label: LEG_B, length: 0.1858631812505635, volume: 0.11373040752351098, height: 0.13516483516483513}
- {id: 6, label: LEG_A, length: 0.18979666770464027, volume: 0.11586206896551723,
  height: 0.1458885941644562}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
