id: syn-0902
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18463166046402932, volume: 0.11915626345243222,
  height: 0.7021021021021021}
- {id: 1, label: HEAD, length: 0.0915693968213566, volume: 0.12965992251399053, height: 0.8908320084790671}
- {id: 2, label: LEG_B, length: 0.22388672187379133, volume: 0.21498062849763241,
  height: 0.27131782945736416}
- {id: 3, label: BODY, length: 0.0827739104091653, volume: 0.20275505811450711, height: 0.6563706563706565}
- {id: 4, label: ARM_A, length: 0.148178846532576, volume: 0.09608265174343524, height: 0.7500979240109673}
- {id: 5, label: LEG_A, length: 0.22764699797858565, volume: 0.23452432199741716,
  height: 0.277134277134277}
- {id: 6, label: UNLABELED, length: 0.019846378849435967, volume: 0.0010331467929401638,
  height: 0.6013513513513513}
- {id: 7, label: UNLABELED, length: 0.021466087071059785, volume: 0.0018080068876452865,
  height: 0.5945945945945946}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
