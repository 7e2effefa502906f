id: syn-2983
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.015459884960877046, volume: 0.0006100815984137878,
  height: 0.9633333333333333}
- {id: 1, label: UNLABELED, length: 0.015459884960877033, volume: 0.0005338213986120643,
  height: 0.9899999999999999}
- {id: 2, label: ARM_B, length: 0.16587638709471145, volume: 0.09944330054144741,
  height: 0.8576344086021505}
- {id: 3, label: BODY, length: 0.06947013700729858, volume: 0.1757035003431709, height: 0.6333333333333333}
- {id: 4, label: UNLABELED, length: 0.013597958810541209, volume: 0.005414474185922368,
  height: 0.7481481481481481}
- {id: 5, label: HEAD, length: 0.07702378189729943, volume: 0.12194005948295583, height: 0.8727777777777778}
- {id: 6, label: LEG_B, length: 0.2333610339573012, volume: 0.2489132921528254, height: 0.2663492063492063}
- {id: 7, label: ARM_A, length: 0.17448337869039438, volume: 0.10119728513688706,
  height: 0.8887687687687685}
- {id: 8, label: LEG_A, length: 0.2352675526206998, volume: 0.2462441851597651, height: 0.2609929078014184}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
