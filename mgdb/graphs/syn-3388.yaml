id: syn-3388
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.21854422680765134, volume: 0.12648890501239496,
  height: 0.8386100386100386}
- {id: 1, label: BODY_LEGS, length: 0.23021335570405907, volume: 0.4866678759296209,
  height: 0.5415540540540541}
- {id: 2, label: HEAD, length: 0.08321341425194648, volume: 0.12890743092085374, height: 0.9111969111969112}
- {id: 3, label: ARM_A, length: 0.16878682530559636, volume: 0.10998246568716367,
  height: 0.7216216216216217}
- {id: 4, label: LEG_B, length: 0.15271399901488658, volume: 0.07600217667331763,
  height: 0.13027027027027027}
- {id: 5, label: LEG_A, length: 0.14652817891586023, volume: 0.07195114577664914,
  height: 0.13063063063063063}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
