id: syn-4431
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2550
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2550
nodes:
- {id: 0, label: ARM_A, length: 0.14233638057075068, volume: 0.09397278029812055,
  height: 0.664855072463768}
- {id: 1, label: HEAD, length: 0.08243549599209496, volume: 0.11095268956578094, height: 0.8388605442176871}
- {id: 2, label: BODY_LEGS, length: 0.1500826159738116, volume: 0.3822423849643552,
  height: 0.5894982993197281}
- {id: 3, label: ARM_B, length: 0.2014635014086774, volume: 0.09578742709008424, height: 0.8797268907563025}
- {id: 4, label: LEG_A, length: 0.20864321884484735, volume: 0.15385612443292287,
  height: 0.21428571428571425}
- {id: 5, label: LEG_B, length: 0.21503878720981795, volume: 0.16318859364873622,
  height: 0.21428571428571425}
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
