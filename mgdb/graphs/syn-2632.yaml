id: syn-2632
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19516235897489287, volume: 0.09130525005187799,
  height: 0.8379411764705883}
- {id: 1, label: BODY_LEGS, length: 0.17666465111203966, volume: 0.5109981323926126,
  height: 0.5762464985994399}
- {id: 2, label: LEG_B, length: 0.17087536136735834, volume: 0.08850383897074082,
  height: 0.1780154486036839}
- {id: 3, label: BODY, length: 0.018900083444661313, volume: 0.018053538078439513,
  height: 0.7941176470588236}
- {id: 4, label: HEAD, length: 0.07690346346388376, volume: 0.10562357335546796, height: 0.8941176470588236}
- {id: 5, label: LEG_A, length: 0.16156714560530855, volume: 0.09213529777962233,
  height: 0.1883578431372549}
- {id: 6, label: ARM_A, length: 0.19992693603185552, volume: 0.09338036937123886,
  height: 0.9244582043343655}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
