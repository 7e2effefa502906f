id: syn-2985
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.0165142990759072, volume: 0.0012708380055318832,
  height: 0.4725274725274725}
- {id: 1, label: UNLABELED, length: 0.0310411486839331, volume: 0.0032144726022277047,
  height: 0.4505494505494506}
- {id: 2, label: ARM_B, length: 0.14610121885555166, volume: 0.09172460192868356,
  height: 0.6377289377289377}
- {id: 3, label: BODY, length: 0.013483868731896153, volume: 0.012035583464154894,
  height: 0.7362637362637362}
- {id: 4, label: HEAD, length: 0.06540542712743803, volume: 0.11871122075203708, height: 0.8241758241758241}
- {id: 5, label: LOWBODY, length: 0.10516550735955431, volume: 0.2851909994767138,
  height: 0.6095571095571095}
- {id: 6, label: ARM_A, length: 0.18169982786879513, volume: 0.09942438513867086,
  height: 0.8734598734598735}
- {id: 7, label: LEG_B, length: 0.22001625869198718, volume: 0.1912984974209464, height: 0.2399267399267399}
- {id: 8, label: LEG_A, length: 0.22057244360493725, volume: 0.19712940121103387,
  height: 0.24183964183964185}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
