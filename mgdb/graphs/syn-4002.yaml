id: syn-4002
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.1378931555493887, volume: 0.10709059465212187, height: 0.7121212121212123}
- {id: 1, label: HEAD, length: 0.07786008914875928, volume: 0.12970599973393643, height: 0.9155982905982906}
- {id: 2, label: LEG_A, length: 0.23409239801696846, volume: 0.16788612478382337,
  height: 0.21189458689458684}
- {id: 3, label: BODY, length: 0.1427866236184993, volume: 0.34402022083277906, height: 0.6394444444444444}
- {id: 4, label: ARM_B, length: 0.1949399473752693, volume: 0.09551682852201676, height: 0.8665674603174603}
- {id: 5, label: LEG_B, length: 0.2124277862911149, volume: 0.1557802314753226, height: 0.23611111111111105}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
