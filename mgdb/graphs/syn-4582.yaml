id: syn-4582
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2895
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2895
nodes:
- {id: 0, label: ARM_A, length: 0.17831877995564208, volume: 0.0960923623445826, height: 0.8813131313131312}
- {id: 1, label: LEG_B, length: 0.2829211867235339, volume: 0.22877442273534634, height: 0.2770833333333334}
- {id: 2, label: BODY_ARM, length: 0.13504272542360596, volume: 0.29849023090586146,
  height: 0.6666666666666666}
- {id: 3, label: HEAD_UPARM, length: 0.113045223948009, volume: 0.15488454706927174,
  height: 0.8958333333333334}
- {id: 4, label: LEG_A, length: 0.290672083949209, volume: 0.22175843694493783, height: 0.25826719576719576}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
