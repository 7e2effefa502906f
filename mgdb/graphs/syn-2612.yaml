id: syn-2612
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24671835435053338, volume: 0.22782874617737006,
  height: 0.2757155635062613}
- {id: 1, label: BODY, length: 0.09171630409466966, volume: 0.22262996941896024, height: 0.6802325581395348}
- {id: 2, label: ARM_B, length: 0.17897168378776143, volume: 0.09857288481141693,
  height: 0.7463662790697674}
- {id: 3, label: LEG_A, length: 0.25945139315102994, volume: 0.23598369011213047,
  height: 0.2900394910048266}
- {id: 4, label: UNLABELED, length: 0.011727019567794405, volume: 0.004791029561671764,
  height: 0.8023255813953489}
- {id: 5, label: HEAD_UPARM, length: 0.08897578429948892, volume: 0.13679918450560655,
  height: 0.9121447028423774}
- {id: 6, label: ARM_A, length: 0.12243946074872224, volume: 0.07339449541284404,
  height: 0.7616279069767442}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
