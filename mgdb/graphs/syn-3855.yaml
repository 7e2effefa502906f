id: syn-3855
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 510
nodes:
- {id: 0, label: LEG_B, length: 0.24655368207433817, volume: 0.25177887246852765,
  height: 0.31279771355986025}
- {id: 1, label: LEG_A, length: 0.21831594113292738, volume: 0.24096880131362888,
  height: 0.3770620581304008}
- {id: 2, label: LOWBODY, length: 0.0658753453486096, volume: 0.15558292282430214,
  height: 0.6987788331071914}
- {id: 3, label: BODY, length: 0.023315048112060872, volume: 0.03667214012041599,
  height: 0.7835820895522388}
- {id: 4, label: ARM_A, length: 0.1742159547125946, volume: 0.10714285714285715, height: 0.7123005661348429}
- {id: 5, label: HEAD, length: 0.09245983827058508, volume: 0.12383689107827038, height: 0.896455223880597}
- {id: 6, label: ARM_B, length: 0.1792641903488843, volume: 0.08401751505199781, height: 0.7751243781094527}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
