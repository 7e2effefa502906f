id: syn-2563
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1660748170412527, volume: 0.10497585555322277, height: 0.696774193548387}
- {id: 1, label: LEG_B, length: 0.259409609557924, volume: 0.25950031492756664, height: 0.2719618055555556}
- {id: 2, label: HEAD, length: 0.08414174554744445, volume: 0.11421373084190636, height: 0.8992647058823529}
- {id: 3, label: BODY, length: 0.07722890366747256, volume: 0.1960948981734201, height: 0.6752450980392156}
- {id: 4, label: LEG_A, length: 0.2507491781333781, volume: 0.2384001679613689, height: 0.2804078014184397}
- {id: 5, label: ARM_A, length: 0.16239574605252807, volume: 0.08681503254251523,
  height: 0.7818965517241377}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
