id: syn-0546
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.23891730916912413, volume: 0.21588197005858104,
  height: 0.3996702181633689}
- {id: 1, label: ARM_B, length: 0.14918064758202815, volume: 0.10870036884356692,
  height: 0.7194894146948942}
- {id: 2, label: BODY, length: 0.0859909119506913, volume: 0.1945107398568019, height: 0.6788975864318331}
- {id: 3, label: LEG_A, length: 0.27702145974296527, volume: 0.2653504013885875, height: 0.263285728164772}
- {id: 4, label: HEAD, length: 0.08724251738715776, volume: 0.12139292688218702, height: 0.9027397260273973}
- {id: 5, label: ARM_A, length: 0.1616471541680334, volume: 0.09416359297027554, height: 0.7164383561643834}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
