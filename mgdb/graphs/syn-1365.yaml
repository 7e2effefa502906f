id: syn-1365
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03207371340185729, volume: 0.0013689253935660508,
  height: 0.5921052631578946}
- {id: 1, label: ARM_A, length: 0.18834869617939254, volume: 0.09787816563997263,
  height: 0.7373294346978558}
- {id: 2, label: BODY_ARM, length: 0.10791012776439052, volume: 0.25297741273100616,
  height: 0.702485380116959}
- {id: 3, label: HEAD_UPARM, length: 0.10890993830940976, volume: 0.1592060232717317,
  height: 0.9013157894736841}
- {id: 4, label: LEG_B, length: 0.26751584004260137, volume: 0.24134154688569473,
  height: 0.32894736842105265}
- {id: 5, label: LEG_A, length: 0.2952416843023485, volume: 0.24722792607802876, height: 0.3078399122807018}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
