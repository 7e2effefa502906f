id: syn-0224
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22301371880868087, volume: 0.1121816101643885, height: 0.757314974182444}
- {id: 1, label: BODY_LEGS, length: 0.42238607046835813, volume: 0.6555669296079967,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.127638370211968, volume: 0.12169567050039139, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.226961840510993, volume: 0.11055578972722346, height: 0.7523888658080596}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
