id: syn-3385
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19573245096299305, volume: 0.12297109756833405,
  height: 0.8332420591456737}
- {id: 1, label: BODY_LEGS, length: 0.2200376945366643, volume: 0.530803113497858,
  height: 0.5182357336322032}
- {id: 2, label: HEAD, length: 0.09635102271804447, volume: 0.12478127074156763, height: 0.8970883534136547}
- {id: 3, label: LEG_B, length: 0.14635661576861694, volume: 0.06727810293851445,
  height: 0.1050126431652536}
- {id: 4, label: LEG_A, length: 0.13108396687985402, volume: 0.06607132082302541,
  height: 0.1176372155287818}
- {id: 5, label: ARM_A, length: 0.21043824913382722, volume: 0.08809509443070054,
  height: 0.7597495244134435}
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
