id: syn-0102
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18912857185725285, volume: 0.09208327001975383,
  height: 0.8390083632019116}
- {id: 1, label: LEG_B, length: 0.16795460747765714, volume: 0.07886339462087827,
  height: 0.16025641025641027}
- {id: 2, label: BODY_LEGS, length: 0.194987919412325, volume: 0.5456617535328977,
  height: 0.5558361391694725}
- {id: 3, label: BODY, length: 0.016797076484707886, volume: 0.01701869016866737,
  height: 0.8040123456790124}
- {id: 4, label: HEAD, length: 0.08465927233037297, volume: 0.1057590031910044, height: 0.9097222222222221}
- {id: 5, label: LEG_A, length: 0.1621197975958711, volume: 0.07795167907612824, height: 0.16346153846153844}
- {id: 6, label: ARM_A, length: 0.18435275484181302, volume: 0.08266220939067011,
  height: 0.9195402298850573}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
