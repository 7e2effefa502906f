id: syn-0931
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20699010690605546, volume: 0.13138038171327118,
  height: 0.8340664711632452}
- {id: 1, label: HEAD, length: 0.08658894163623686, volume: 0.1270306258322237, height: 0.9147727272727272}
- {id: 2, label: BODY_LEGS, length: 0.21060173109590322, volume: 0.49471815357301374,
  height: 0.538547237076649}
- {id: 3, label: ARM_A, length: 0.20076417530317764, volume: 0.09738126941855303,
  height: 0.6776094276094277}
- {id: 4, label: LEG_B, length: 0.14590497084714987, volume: 0.07376830892143808,
  height: 0.13429752066115702}
- {id: 5, label: LEG_A, length: 0.14915007421147697, volume: 0.07572126054150022,
  height: 0.13223140495867763}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
