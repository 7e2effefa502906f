id: syn-0929
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.20396262524658063, volume: 0.5016820113314446,
  height: 0.5277777777777778}
- {id: 1, label: ARM_B, length: 0.19698905867298214, volume: 0.10720609065155806,
  height: 0.8381076388888888}
- {id: 2, label: LEG_B, length: 0.14576078384252336, volume: 0.07241501416430594,
  height: 0.14641203703703703}
- {id: 3, label: BODY, length: 0.0348354224673855, volume: 0.043820821529745035, height: 0.7862654320987653}
- {id: 4, label: LEG_A, length: 0.15933711853480245, volume: 0.07577903682719545,
  height: 0.15555555555555556}
- {id: 5, label: HEAD, length: 0.0766601721148736, volume: 0.11517351274787534, height: 0.9093364197530864}
- {id: 6, label: ARM_A, length: 0.18245481912085243, volume: 0.08392351274787534,
  height: 0.9323116219667943}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
