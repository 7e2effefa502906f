id: syn-0176
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24005633870347542, volume: 0.09303030303030302,
  height: 0.7413403614457832}
- {id: 1, label: BODY_LEGS, length: 0.41279086416379335, volume: 0.7139393939393939,
  height: 0.36953528399311525}
- {id: 2, label: HEAD, length: 0.10709645842925584, volume: 0.10343434343434342, height: 0.9029057406094968}
- {id: 3, label: ARM_A, length: 0.24005633870347548, volume: 0.08959595959595959,
  height: 0.7413403614457832}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
