id: syn-3972
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3930
nodes:
- {id: 0, label: ARM_B, length: 0.202131528924645, volume: 0.09528327460016266, height: 0.8198106828938471}
- {id: 1, label: HEAD, length: 0.08600037651535519, volume: 0.11791813499593387, height: 0.757944557133198}
- {id: 2, label: BODY_LEGS, length: 0.14151698079048558, volume: 0.379506641366224,
  height: 0.5001473622163277}
- {id: 3, label: ARM_A, length: 0.19356573021485254, volume: 0.10246679316888048,
  height: 0.8025078369905956}
- {id: 4, label: LEG_B, length: 0.17503911710185718, volume: 0.14787205204662512,
  height: 0.19181806945989374}
- {id: 5, label: LEG_A, length: 0.20174626645280438, volume: 0.15695310382217406,
  height: 0.17117421681316208}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
