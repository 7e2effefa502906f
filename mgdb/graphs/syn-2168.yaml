id: syn-2168
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c4
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 0
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.07733965149805634, volume: 0.1630592678675189,
  height: 0.907456140350877}
- {id: 1, label: ARM_B, length: 0.12358578108352765, volume: 0.08280069726902964,
  height: 0.8118022328548642}
- {id: 2, label: LOWBODY, length: 0.03044084634879071, volume: 0.024767576990122022,
  height: 0.7708333333333333}
- {id: 3, label: LOWBODY, length: 0.0768327471084992, volume: 0.19683323649041257,
  height: 0.638157894736842}
- {id: 4, label: LEG_B, length: 0.23377412796096692, volume: 0.21506391632771643,
  height: 0.2600114416475973}
- {id: 5, label: BODY, length: 0.046006320118470716, volume: 0.025203370133643228,
  height: 0.8552631578947367}
- {id: 6, label: ARM_A, length: 0.10993248453647016, volume: 0.09253341080766996,
  height: 0.8369883040935671}
- {id: 7, label: LEG_A, length: 0.21747868065838047, volume: 0.19530796048808832,
  height: 0.2462814645308923}
- {id: 8, label: UNLABELED, length: 0.013114552452308274, volume: 0.0003631609529343405,
  height: 0.8991228070175438}
- {id: 9, label: UNLABELED, length: 0.02714382370954647, volume: 0.0005810575246949448,
  height: 0.9111842105263156}
- {id: 10, label: UNLABELED, length: 0.044350984524982914, volume: 0.003486345148169669,
  height: 0.8944235588972431}
edges:
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 6]
- [1, 10]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [5, 9]
- [5, 10]
- [6, 10]
- [8, 9]
- [8, 10]
- [9, 10]
