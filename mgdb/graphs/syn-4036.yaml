id: syn-4036
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1530
nodes:
- {id: 0, label: ARM_B, length: 0.1881199243587718, volume: 0.10353915662650602, height: 0.7890804597701151}
- {id: 1, label: LEG_B, length: 0.24624802893472944, volume: 0.26267570281124497,
  height: 0.2636669470142977}
- {id: 2, label: LOWBODY, length: 0.059827188230449545, volume: 0.14118975903614459,
  height: 0.5689655172413792}
- {id: 3, label: BODY, length: 0.013190770804776077, volume: 0.015060240963855422,
  height: 0.689655172413793}
- {id: 4, label: HEAD, length: 0.10111443969414409, volume: 0.11784638554216868, height: 0.8534482758620688}
- {id: 5, label: LEG_A, length: 0.2612717685906861, volume: 0.2781124497991968, height: 0.23667711598746088}
- {id: 6, label: ARM_A, length: 0.13022787938644295, volume: 0.08157630522088354,
  height: 0.6941529235382307}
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
