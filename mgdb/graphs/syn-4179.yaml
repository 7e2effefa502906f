id: syn-4179
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_A, length: 0.16263684299483097, volume: 0.09176354192431363,
  height: 0.13728395061728393}
- {id: 1, label: LEG_B, length: 0.16619872670710942, volume: 0.0891664605490972, height: 0.1552}
- {id: 2, label: BODY_LEGS, length: 0.21509680165143427, volume: 0.47736829087311405,
  height: 0.5333333333333333}
- {id: 3, label: ARM_B, length: 0.19949484378656532, volume: 0.10870640613405887,
  height: 0.6908333333333334}
- {id: 4, label: BODY, length: 0.023626320340905522, volume: 0.016695523126391294,
  height: 0.7799999999999999}
- {id: 5, label: HEAD, length: 0.09485300253768089, volume: 0.12639129359386594, height: 0.8999999999999999}
- {id: 6, label: ARM_A, length: 0.13809346198147363, volume: 0.08990848379915904,
  height: 0.6696969696969698}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
