id: syn-4027
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1260
nodes:
- {id: 0, label: ARM_A, length: 0.22278818630683075, volume: 0.08685384413539754,
  height: 0.8572222222222222}
- {id: 1, label: LEG_B, length: 0.26004844499504054, volume: 0.23510889530307005,
  height: 0.34803921568627466}
- {id: 2, label: HEAD, length: 0.09822060235981633, volume: 0.11309367620047232, height: 0.8500000000000001}
- {id: 3, label: BODY_ARM, length: 0.14011878559341306, volume: 0.30661243768039886,
  height: 0.6416666666666667}
- {id: 4, label: LEG_A, length: 0.27882398074489934, volume: 0.25833114668066126,
  height: 0.2710526315789474}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
