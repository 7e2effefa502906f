id: syn-2165
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10001191320973321, volume: 0.0686553394326132, height: 0.8073308270676691}
- {id: 1, label: BODY_ARM, length: 0.06963851114158454, volume: 0.12677788882909202,
  height: 0.638157894736842}
- {id: 2, label: UNLABELED, length: 0.024934183187701683, volume: 0.009994618282463287,
  height: 0.7368421052631579}
- {id: 3, label: HEAD_UPARM, length: 0.11120844233500116, volume: 0.23202890751134006,
  height: 0.8815789473684209}
- {id: 4, label: LEG_B, length: 0.2915577048067584, volume: 0.22687783501191663, height: 0.25959429824561403}
- {id: 5, label: ARM_A, length: 0.09647164189651897, volume: 0.07688167909587146,
  height: 0.7219298245614036}
- {id: 6, label: LEG_A, length: 0.30617760342270206, volume: 0.2587837318367033, height: 0.3035495716034272}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
