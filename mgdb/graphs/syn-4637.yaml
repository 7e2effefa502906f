id: syn-4637
topology: FULL+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_B, length: 0.3185739137539185, volume: 0.129547471162378, height: 0.1855636123928807}
- {id: 1, label: FULL, length: 0.4168100801134916, volume: 0.7307009760425909, height: 0.7012195121951219}
- {id: 2, label: LEG_A, length: 0.26461600613258995, volume: 0.13975155279503104,
  height: 0.23801513877207742}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
