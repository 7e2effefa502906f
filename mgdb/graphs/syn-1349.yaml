id: syn-1349
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024669644903220916, volume: 0.0009301089556205155,
  height: 0.5742971887550201}
- {id: 1, label: ARM_B, length: 0.1615117878548648, volume: 0.08769598724422004, height: 0.6980780263912794}
- {id: 2, label: BODY, length: 0.0891307540806144, volume: 0.2222960403933032, height: 0.6325301204819279}
- {id: 3, label: UNLABELED, length: 0.011853916013004702, volume: 0.006909380813180973,
  height: 0.746987951807229}
- {id: 4, label: HEAD, length: 0.07696168987937922, volume: 0.10696252989635929, height: 0.8433734939759038}
- {id: 5, label: ARM_A, length: 0.15875586176318404, volume: 0.10616529364868456,
  height: 0.8756626506024097}
- {id: 6, label: LEG_B, length: 0.24437193876782878, volume: 0.24634600053149083,
  height: 0.2705823293172691}
- {id: 7, label: LEG_A, length: 0.23274440673790317, volume: 0.22269465851714057,
  height: 0.24949799196787156}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [6, 7]
