id: syn-0081
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27285289456023243, volume: 0.2555800062873311, height: 0.2652885443583118}
- {id: 1, label: BODY_ARM, length: 0.07686070847312801, volume: 0.17871738447029237,
  height: 0.6590608465608466}
- {id: 2, label: LEG_A, length: 0.2651995244679477, volume: 0.24190506130147754, height: 0.26496554694229113}
- {id: 3, label: ARM_B, length: 0.18563072189527294, volume: 0.10059729644765798,
  height: 0.7078544061302682}
- {id: 4, label: BODY, length: 0.018362767040119018, volume: 0.014932411191449231,
  height: 0.7708333333333333}
- {id: 5, label: HEAD_UPARM, length: 0.08797804308172738, volume: 0.14366551398931154,
  height: 0.8958333333333334}
- {id: 6, label: ARM_A, length: 0.09311534048157266, volume: 0.06460232631248036,
  height: 0.7129629629629629}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
