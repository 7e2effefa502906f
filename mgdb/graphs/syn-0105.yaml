id: syn-0105
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20299320940979934, volume: 0.1156196943972835, height: 0.7473875511131306}
- {id: 1, label: BODY_LEGS, length: 0.16832475977109781, volume: 0.47164685908319176,
  height: 0.6109762020398252}
- {id: 2, label: HEAD, length: 0.08158144077571818, volume: 0.11748726655348046, height: 0.9144095341278441}
- {id: 3, label: LEG_A, length: 0.19091633870430516, volume: 0.11154499151103564,
  height: 0.20554577464788737}
- {id: 4, label: LEG_B, length: 0.16771800883629548, volume: 0.09796264855687606,
  height: 0.2563380281690142}
- {id: 5, label: ARM_A, length: 0.1884662425027839, volume: 0.08573853989813242, height: 0.7775619232637201}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
