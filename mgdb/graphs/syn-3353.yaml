id: syn-3353
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.02380050228963607, volume: 0.0015678707109690647,
  height: 0.9622222222222221}
- {id: 1, label: ARM_B, length: 0.15043304362196028, volume: 0.10311765060604233,
  height: 0.8533333333333336}
- {id: 2, label: UNLABELED, length: 0.02380050228963608, volume: 0.00180908158957969,
  height: 0.988888888888889}
- {id: 3, label: HEAD, length: 0.07900686883364402, volume: 0.12808297654224204, height: 0.8733333333333334}
- {id: 4, label: UNLABELED, length: 0.011414209926955675, volume: 0.0044624012542965686,
  height: 0.7466666666666666}
- {id: 5, label: BODY, length: 0.05892604332366083, volume: 0.15630464933968521, height: 0.6333333333333333}
- {id: 6, label: ARM_A, length: 0.16305249221104556, volume: 0.11156003135741421,
  height: 0.8803921568627451}
- {id: 7, label: LEG_B, length: 0.22404887346783486, volume: 0.2417536030874992, height: 0.2663492063492063}
- {id: 8, label: LEG_A, length: 0.21128827329955044, volume: 0.24796478321172286,
  height: 0.2747286821705426}
- {id: 9, label: UNLABELED, length: 0.01985400240282968, volume: 0.0004824217572212506,
  height: 0.9388888888888888}
- {id: 10, label: UNLABELED, length: 0.017516862646820893, volume: 0.0010251462340951575,
  height: 0.9386666666666666}
- {id: 11, label: UNLABELED, length: 0.016858325686425375, volume: 0.0018693843092323465,
  height: 0.9377777777777778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 10]
- [6, 11]
- [7, 8]
- [9, 11]
- [10, 11]
