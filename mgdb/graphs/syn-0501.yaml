id: syn-0501
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18334215117465072, volume: 0.09412790064277154,
  height: 0.7896396396396397}
- {id: 1, label: LOWBODY, length: 0.08603814398972034, volume: 0.25634600719032574,
  height: 0.6554054054054054}
- {id: 2, label: LEG_B, length: 0.2229364415438766, volume: 0.21353088571739842, height: 0.2937411095305832}
- {id: 3, label: BODY, length: 0.014266305566368471, volume: 0.012201764898137051,
  height: 0.7837837837837838}
- {id: 4, label: HEAD, length: 0.08967977555137505, volume: 0.11744198714456913, height: 0.8986486486486487}
- {id: 5, label: ARM_A, length: 0.16641967710710376, volume: 0.09750517485564877,
  height: 0.7612612612612613}
- {id: 6, label: LEG_A, length: 0.2373175050669051, volume: 0.20884627955114937, height: 0.2644787644787644}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
