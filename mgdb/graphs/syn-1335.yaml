id: syn-1335
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024672626427604476, volume: 0.0009676527508985347,
  height: 0.5670995670995671}
- {id: 1, label: ARM_B, length: 0.16188779624590766, volume: 0.09234171965717446,
  height: 0.7288760622093956}
- {id: 2, label: LEG_B, length: 0.2612092728310469, volume: 0.267348631462538, height: 0.2923019009975532}
- {id: 3, label: BODY, length: 0.01185534865379758, volume: 0.012303013547138513,
  height: 0.8051948051948051}
- {id: 4, label: HEAD, length: 0.07216642568505034, volume: 0.10464473320431296, height: 0.9090909090909092}
- {id: 5, label: LOWBODY, length: 0.07755025931511987, volume: 0.1946364390378767,
  height: 0.6942640692640694}
- {id: 6, label: ARM_A, length: 0.1788042890532165, volume: 0.0955211501244125, height: 0.7311688311688311}
- {id: 7, label: LEG_A, length: 0.21185398178825657, volume: 0.23223666021564834,
  height: 0.4753659039373325}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
