id: syn-4398
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1830
nodes:
- {id: 0, label: LEG_B, length: 0.28283340742160135, volume: 0.24889365696660856,
  height: 0.25823129251700677}
- {id: 1, label: BODY, length: 0.07878738149662477, volume: 0.17902641813061554, height: 0.6738888888888889}
- {id: 2, label: LEG_A, length: 0.2581097057026827, volume: 0.23923829958428322, height: 0.2869696969696968}
- {id: 3, label: ARM_B, length: 0.16212556182925444, volume: 0.10004023065575969,
  height: 0.8798290598290599}
- {id: 4, label: HEAD_UPARM, length: 0.08315757171527101, volume: 0.15757006839211482,
  height: 0.8863888888888889}
- {id: 5, label: ARM_A, length: 0.1349863718345657, volume: 0.07523132627061821, height: 0.8058585858585858}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
