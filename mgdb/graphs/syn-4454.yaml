id: syn-4454
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.17583420202288771, volume: 0.10476062399139323,
  height: 0.7670781893004118}
- {id: 1, label: LEG_B, length: 0.2507085817765668, volume: 0.24825174825174823, height: 0.2840381752911304}
- {id: 2, label: LOWBODY, length: 0.07801206120625545, volume: 0.1927111350188273,
  height: 0.6723251028806586}
- {id: 3, label: BODY, length: 0.012557198431363206, volume: 0.014389456697149004,
  height: 0.7777777777777778}
- {id: 4, label: HEAD, length: 0.09343559656847003, volume: 0.1167294244217321, height: 0.8950617283950618}
- {id: 5, label: LEG_A, length: 0.23235992511118791, volume: 0.24125874125874125,
  height: 0.3269645306682344}
- {id: 6, label: ARM_A, length: 0.15709243488326885, volume: 0.08189887036040881,
  height: 0.785375118708452}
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
