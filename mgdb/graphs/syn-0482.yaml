id: syn-0482
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 0
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.032038020579126594, volume: 0.0014776085473971357,
  height: 0.6011904761904762}
- {id: 1, label: ARM_A, length: 0.20881859976354072, volume: 0.1267333484882928, height: 0.7564373897707231}
- {id: 2, label: BODY_ARM, length: 0.08601267017011922, volume: 0.17992725619458966,
  height: 0.6785714285714286}
- {id: 3, label: HEAD_UPARM, length: 0.11827849069747119, volume: 0.21027506251420777,
  height: 0.8857142857142858}
- {id: 4, label: LEG_B, length: 0.259786428381435, volume: 0.24437372130029553, height: 0.3214285714285714}
- {id: 5, label: LEG_A, length: 0.29506579040830727, volume: 0.23721300295521708,
  height: 0.3055194805194805}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
