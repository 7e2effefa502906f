id: syn-0080
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18096919718029644, volume: 0.09131939220701067,
  height: 0.7383040935672515}
- {id: 1, label: LEG_B, length: 0.2526439483806698, volume: 0.23484278621934707, height: 0.2665173572228443}
- {id: 2, label: BODY, length: 0.09718840982983482, volume: 0.23755077478561756, height: 0.6710526315789473}
- {id: 3, label: UNLABELED, length: 0.015159525911319497, volume: 0.007221302843387994,
  height: 0.7894736842105263}
- {id: 4, label: LEG_A, length: 0.2474633697116806, volume: 0.21558597863697906, height: 0.2766081871345029}
- {id: 5, label: HEAD, length: 0.09682609311497344, volume: 0.12968256356250937, height: 0.9013157894736841}
- {id: 6, label: ARM_A, length: 0.10974945587122538, volume: 0.08379720174514818,
  height: 0.755540166204986}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
