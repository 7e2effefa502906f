id: syn-0905
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.11606281128621508, volume: 0.24061692074529734,
  height: 0.6875}
- {id: 1, label: LEG_B, length: 0.2853152983527755, volume: 0.21645716323437642, height: 0.28538359788359785}
- {id: 2, label: HEAD_UPARM, length: 0.09135388793293976, volume: 0.16715699384862265,
  height: 0.9027777777777778}
- {id: 3, label: LEG_A, length: 0.29310561978434563, volume: 0.2712846572167246, height: 0.27839506172839495}
- {id: 4, label: ARM_A, length: 0.21416238264372403, volume: 0.10448426495497906,
  height: 0.8454861111111112}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
