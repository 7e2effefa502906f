id: syn-4330
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARMS_BODY/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 930
nodes:
- {id: 0, label: ARM_A, length: 0.11812843638833066, volume: 0.119, height: 0.6763513513513512}
- {id: 1, label: BODY_LEGS, length: 0.48445321332383845, volume: 0.31062499999999993,
  height: 0.20772695772695773}
- {id: 2, label: BODY, length: 0.023915844033381525, volume: 0.020499999999999997,
  height: 0.7499999999999999}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11369843908867194, volume: 0.1855, height: 0.8798008534850641}
- {id: 4, label: BODY_LEGS, length: 0.12350339967983433, volume: 0.29062499999999997,
  height: 0.5945945945945945}
- {id: 5, label: ARM_B, length: 0.13630066748594305, volume: 0.07375, height: 0.7065637065637066}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
