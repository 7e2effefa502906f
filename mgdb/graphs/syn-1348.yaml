id: syn-1348
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1617369471402622, volume: 0.09838688174910012, height: 0.6555733761026465}
- {id: 1, label: HEAD, length: 0.07159504456676843, volume: 0.11865084655379284, height: 0.8421926910299004}
- {id: 2, label: BODY, length: 0.0970205707826208, volume: 0.2495667244367418, height: 0.6401468788249695}
- {id: 3, label: LEG_B, length: 0.24587111187384747, volume: 0.21263831489134782,
  height: 0.2770475227502528}
- {id: 4, label: ARM_A, length: 0.17697563474638311, volume: 0.0926543127582989, height: 0.88532477947073}
- {id: 5, label: LEG_A, length: 0.24680069089011808, volume: 0.22810291961071857,
  height: 0.2727713178294574}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
