id: syn-2566
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1539649107457599, volume: 0.10727291644990117, height: 0.7168724279835392}
- {id: 1, label: LOWBODY, length: 0.08642132214571785, volume: 0.20726251170533763,
  height: 0.691358024691358}
- {id: 2, label: BODY, length: 0.013087776587222199, volume: 0.010404744563520966,
  height: 0.8148148148148149}
- {id: 3, label: HEAD, length: 0.07094473860032646, volume: 0.10571220476537302, height: 0.9135802469135804}
- {id: 4, label: LEG_B, length: 0.24334324243812328, volume: 0.24149412131932163,
  height: 0.2680436847103514}
- {id: 5, label: ARM_A, length: 0.1527769296634953, volume: 0.08063677036728747, height: 0.7861552028218695}
- {id: 6, label: LEG_A, length: 0.25568717839671984, volume: 0.24648839870981168,
  height: 0.2759622367465505}
- {id: 7, label: UNLABELED, length: 0.023773901422635066, volume: 0.0007283321194464675,
  height: 0.6567901234567902}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [5, 7]
