id: syn-0483
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026420071933391298, volume: 0.001975633849193283,
  height: 0.5555555555555556}
- {id: 1, label: ARM_A, length: 0.18350740854845485, volume: 0.10690374272856987,
  height: 0.7419410150891632}
- {id: 2, label: UNLABELED, length: 0.019159732906638943, volume: 0.000439029744265174,
  height: 0.5625000000000001}
- {id: 3, label: BODY_ARM, length: 0.10022929637666976, volume: 0.250576226539348,
  height: 0.6947167755991285}
- {id: 4, label: HEAD_UPARM, length: 0.09071252359335161, volume: 0.1516847766436176,
  height: 0.9090608465608467}
- {id: 5, label: LEG_B, length: 0.30851365063016883, volume: 0.2430029634507738, height: 0.28592995169082114}
- {id: 6, label: LEG_A, length: 0.2714573160113249, volume: 0.24541762704423228, height: 0.334084084084084}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
