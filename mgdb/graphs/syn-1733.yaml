id: syn-1733
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2410606716761993, volume: 0.25271098538425274, height: 0.4551366843033509}
- {id: 1, label: ARM_B, length: 0.1539400835498133, volume: 0.11513437057991514, height: 0.8155555555555555}
- {id: 2, label: BODY, length: 0.10009885184072452, volume: 0.1820839226779821, height: 0.7146990740740742}
- {id: 3, label: UNLABELED, length: 0.017886873038396468, volume: 0.0068835454974068835,
  height: 0.8333333333333334}
- {id: 4, label: LEG_A, length: 0.27507273406541183, volume: 0.24016973125884014,
  height: 0.28572866344605463}
- {id: 5, label: HEAD, length: 0.06597480806120457, volume: 0.11824611032531825, height: 0.923611111111111}
- {id: 6, label: ARM_A, length: 0.14596597776825007, volume: 0.08477133427628478,
  height: 0.8076923076923077}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
