id: syn-2164
topology: BODY+HEAD_UPARM+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.03200042685838166, volume: 0.040234577982332424,
  height: 0.7131578947368421}
- {id: 1, label: LEG_B, length: 0.31631469248509814, volume: 0.2300497364709376, height: 0.25995979532163743}
- {id: 2, label: LOWARM_A, length: 0.03252508115056933, volume: 0.017073713903941804,
  height: 0.726315789473684}
- {id: 3, label: BODY, length: 0.060976483847728566, volume: 0.10504045727859848,
  height: 0.6372807017543859}
- {id: 4, label: HEAD_UPARM, length: 0.16490278150480162, volume: 0.33642639744636627,
  height: 0.8486842105263157}
- {id: 5, label: LOWARM_A, length: 0.0704939716056836, volume: 0.033553559498181285,
  height: 0.7381578947368421}
- {id: 6, label: LEG_A, length: 0.32278656254773713, volume: 0.23762155741964225,
  height: 0.27126239511823025}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
