id: syn-3395
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.09750996383981614, volume: 0.012431596478705686,
  height: 0.5569620253164557}
- {id: 1, label: ARM_A, length: 0.11141982832242868, volume: 0.09647870568641445,
  height: 0.7541022034692922}
- {id: 2, label: BODY, length: 0.08940244906504578, volume: 0.09017368546276468, height: 0.600361663652803}
- {id: 3, label: LEG_A, length: 0.19431031874886537, volume: 0.09618129907209134,
  height: 0.16455696202531647}
- {id: 4, label: BODY_LEGS, length: 0.09339516309867377, volume: 0.18284558648584343,
  height: 0.4556962025316456}
- {id: 5, label: LEG_B, length: 0.19152642268559908, volume: 0.09713300023792529,
  height: 0.15573456079785195}
- {id: 6, label: HEAD_UPARM, length: 0.10439043500476772, volume: 0.1513799666904592,
  height: 0.904535864978903}
- {id: 7, label: BODY_ARM, length: 0.11804541923480355, volume: 0.2733761598857959,
  height: 0.6774261603375529}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [6, 7]
