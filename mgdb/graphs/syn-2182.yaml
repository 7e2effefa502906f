id: syn-2182
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15827363773417183, volume: 0.09919527015930366,
  height: 0.7401801801801802}
- {id: 1, label: HEAD, length: 0.0964546094721641, volume: 0.1450977171949417, height: 0.8980855855855856}
- {id: 2, label: BODY, length: 0.01873268676910701, volume: 0.016423057973394644,
  height: 0.7702702702702702}
- {id: 3, label: BODY_LEGS, length: 0.1631547826374354, volume: 0.4137789456396781,
  height: 0.5679012345679012}
- {id: 4, label: ARM_A, length: 0.22324242647585255, volume: 0.12251601248152405,
  height: 0.7531531531531532}
- {id: 5, label: LEG_A, length: 0.16467220442758093, volume: 0.10781737559533584,
  height: 0.19594594594594594}
- {id: 6, label: LEG_B, length: 0.17546965248368807, volume: 0.09517162095582196,
  height: 0.2292292292292292}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
