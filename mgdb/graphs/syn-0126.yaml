id: syn-0126
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22982828003081737, volume: 0.10445526020217147,
  height: 0.7537277537277538}
- {id: 1, label: BODY_LEGS, length: 0.42964916462712754, volume: 0.6779296143766379,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.1106942753112376, volume: 0.1146574316735305, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.2298282800308174, volume: 0.10295769374766005, height: 0.7537277537277538}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
