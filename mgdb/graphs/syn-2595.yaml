id: syn-2595
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.022705740868093346, volume: 0.00042648469986139245,
  height: 0.7242798353909465}
- {id: 1, label: ARM_B, length: 0.17899879405404254, volume: 0.11397803603795713,
  height: 0.7946887860082305}
- {id: 2, label: HEAD, length: 0.08464863894476865, volume: 0.11120588548885807, height: 0.894718792866941}
- {id: 3, label: LEG_B, length: 0.2313221378386497, volume: 0.25685041049152363, height: 0.3923778851315084}
- {id: 4, label: BODY, length: 0.0869082253008872, volume: 0.20407292888367629, height: 0.6669915529564655}
- {id: 5, label: ARM_A, length: 0.1573972639402695, volume: 0.08966840814585776, height: 0.7457188371166867}
- {id: 6, label: LEG_A, length: 0.23801919905328914, volume: 0.22379784625226568,
  height: 0.2562962962962963}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
