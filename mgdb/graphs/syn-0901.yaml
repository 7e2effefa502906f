id: syn-0901
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03438634015698954, volume: 0.002431458036388027,
  height: 0.5211267605633803}
- {id: 1, label: ARM_B, length: 0.15773374701403386, volume: 0.10874486459294039,
  height: 0.718851570964247}
- {id: 2, label: UNLABELED, length: 0.018857915899236417, volume: 0.0007545904250859395,
  height: 0.5422535211267606}
- {id: 3, label: LEG_B, length: 0.24358007403416607, volume: 0.23040160979290686,
  height: 0.26979655712050066}
- {id: 4, label: BODY, length: 0.05468983393181879, volume: 0.10488806908694558, height: 0.6971830985915494}
- {id: 5, label: LOWBODY, length: 0.023844421953488276, volume: 0.030518990525698,
  height: 0.6056338028169014}
- {id: 6, label: HEAD_UPARM, length: 0.09760360832171923, volume: 0.20533243900394063,
  height: 0.8802816901408451}
- {id: 7, label: LEG_A, length: 0.2372597820686898, volume: 0.22268801878091724, height: 0.2957746478873239}
- {id: 8, label: ARM_A, length: 0.10715374735587158, volume: 0.0937368994717867, height: 0.6028721347694007}
- {id: 9, label: UNLABELED, length: 0.024890529263986542, volume: 0.0005030602833906263,
  height: 0.5082159624413145}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [8, 9]
