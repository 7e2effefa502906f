id: syn-3752
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.11505854690790347, volume: 0.09517782559169725,
  height: 0.7012987012987012}
- {id: 1, label: LEG_B, length: 0.24190824269299113, volume: 0.13302113656499176,
  height: 0.18532818532818532}
- {id: 2, label: BODY, length: 0.038271524789110146, volume: 0.05151246677635742,
  height: 0.7987012987012987}
- {id: 3, label: BODY_LEGS, length: 0.1727870506541789, volume: 0.37197823060372104,
  height: 0.5909090909090908}
- {id: 4, label: LEG_A, length: 0.22296087666616385, volume: 0.1250474623465384, height: 0.19047619047619044}
- {id: 5, label: HEAD_UPARM, length: 0.09112494987149833, volume: 0.13884318440703708,
  height: 0.9155844155844154}
- {id: 6, label: ARM_A, length: 0.11788880841815429, volume: 0.08441969370965699,
  height: 0.8036669213139801}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
