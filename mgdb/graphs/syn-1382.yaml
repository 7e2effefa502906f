id: syn-1382
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19286724856897874, volume: 0.09494219653179192,
  height: 0.7354074074074074}
- {id: 1, label: BODY, length: 0.016154653641577834, volume: 0.017196531791907516,
  height: 0.7896296296296295}
- {id: 2, label: BODY_LEGS, length: 0.15910883514043572, volume: 0.45173410404624276,
  height: 0.5933333333333333}
- {id: 3, label: HEAD, length: 0.09183018839601004, volume: 0.12572254335260116, height: 0.9063703703703703}
- {id: 4, label: ARM_A, length: 0.18977437672642786, volume: 0.11054913294797689,
  height: 0.7893333333333331}
- {id: 5, label: LEG_A, length: 0.18239302186181952, volume: 0.10765895953757226,
  height: 0.2008080808080808}
- {id: 6, label: LEG_B, length: 0.1678716756647503, volume: 0.09219653179190752, height: 0.2497435897435898}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [5, 6]
