id: syn-1333
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27568070454611304, volume: 0.2434098360655738, height: 0.29462174940898345}
- {id: 1, label: LOWBODY, length: 0.09071406740331116, volume: 0.21429508196721314,
  height: 0.7083333333333334}
- {id: 2, label: LEG_A, length: 0.24247469615259146, volume: 0.23226229508196722,
  height: 0.2986111111111111}
- {id: 3, label: ARM_B, length: 0.16202343027081426, volume: 0.0840655737704918, height: 0.7803497942386831}
- {id: 4, label: BODY, length: 0.017493178840725338, volume: 0.019672131147540985,
  height: 0.8402777777777778}
- {id: 5, label: HEAD, length: 0.06809558969614053, volume: 0.10452459016393444, height: 0.9305555555555557}
- {id: 6, label: ARM_A, length: 0.1435183330903042, volume: 0.1017704918032787, height: 0.6967592592592592}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
