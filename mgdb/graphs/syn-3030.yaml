id: syn-3030
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1849539617679979, volume: 0.10870222087928688, height: 0.7503765060240964}
- {id: 1, label: LEG_B, length: 0.2130755641628083, volume: 0.2396887747393866, height: 0.4180722891566265}
- {id: 2, label: BODY, length: 0.07798265444380502, volume: 0.18122072820667773, height: 0.6813922356091031}
- {id: 3, label: HEAD, length: 0.0806694939159961, volume: 0.11534975071763107, height: 0.9029057406094968}
- {id: 4, label: LEG_A, length: 0.257779981337049, volume: 0.2482248073727149, height: 0.2677881336667424}
- {id: 5, label: ARM_A, length: 0.1855383443723437, volume: 0.10681371808430276, height: 0.7458926615553121}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
