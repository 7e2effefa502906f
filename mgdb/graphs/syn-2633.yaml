id: syn-2633
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.1651485118726047, volume: 0.085768540985336, height: 0.1558689024390244}
- {id: 1, label: BODY_LEGS, length: 0.2021471652860779, volume: 0.5324401308154868,
  height: 0.5673940949935815}
- {id: 2, label: LEG_B, length: 0.162757865112248, volume: 0.0780673066779196, height: 0.1666666666666666}
- {id: 3, label: ARM_B, length: 0.19993323323654583, volume: 0.09621268066251713,
  height: 0.837178642056691}
- {id: 4, label: HEAD, length: 0.08263974617201948, volume: 0.10423040405106022, height: 0.9077743902439025}
- {id: 5, label: ARM_A, length: 0.18737347832050402, volume: 0.10328093680768013,
  height: 0.8477351916376308}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
