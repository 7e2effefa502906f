id: syn-1761
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13458839650077792, volume: 0.08264462809917356,
  height: 0.814935064935065}
- {id: 1, label: LEG_B, length: 0.28182536466789876, volume: 0.2321737459158178, height: 0.2738325504282951}
- {id: 2, label: BODY_ARM, length: 0.0703059057415605, volume: 0.1267537958869883,
  height: 0.6428571428571428}
- {id: 3, label: ARM_A, length: 0.04148384244488187, volume: 0.03440322890640016,
  height: 0.7532467532467532}
- {id: 4, label: HEAD_UPARM, length: 0.09817479101798336, volume: 0.20911012877186239,
  height: 0.8961038961038961}
- {id: 5, label: LOWARM_A, length: 0.0781477533107342, volume: 0.05948491255045166,
  height: 0.7226345083487942}
- {id: 6, label: LEG_A, length: 0.29547394631616325, volume: 0.25542955986930616,
  height: 0.3181818181818182}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
