id: syn-0085
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.09323830515206642, volume: 0.0782918149466192, height: 0.7990867579908677}
- {id: 1, label: LEG_B, length: 0.2941877442006927, volume: 0.22497292279127337, height: 0.26847239518472393}
- {id: 2, label: ARM_A, length: 0.0431065830861248, volume: 0.06483057403682499, height: 0.7343987823439878}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11342617314246421, volume: 0.2243540151632369,
  height: 0.8901423583131883}
- {id: 4, label: BODY, length: 0.0669445357653103, volume: 0.12424570632833049, height: 0.6360730593607307}
- {id: 5, label: LOWARM_A, length: 0.08672734500605, volume: 0.04193099179947392,
  height: 0.7191780821917807}
- {id: 6, label: LEG_A, length: 0.3023693136472915, volume: 0.24137397493424104, height: 0.29223744292237447}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
