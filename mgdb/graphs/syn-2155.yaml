id: syn-2155
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27685414198313113, volume: 0.22725201276013973,
  height: 0.2585924713584288}
- {id: 1, label: BODY_ARM, length: 0.11628632422575821, volume: 0.2514051344371867,
  height: 0.6666666666666666}
- {id: 2, label: LEG_A, length: 0.2791925029983915, volume: 0.2447212517089473, height: 0.2548076923076923}
- {id: 3, label: ARM_A, length: 0.2201167799113854, volume: 0.11993012304420478, height: 0.7754578754578753}
- {id: 4, label: HEAD_UPARM, length: 0.10755025088133388, volume: 0.15669147804952147,
  height: 0.8910256410256411}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
