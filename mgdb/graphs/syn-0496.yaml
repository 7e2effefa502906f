id: syn-0496
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2035948777651502, volume: 0.5195205102826349,
  height: 0.5001268391679351}
- {id: 1, label: ARM_B, length: 0.22638926655583977, volume: 0.12273177169251072,
  height: 0.831453129196884}
- {id: 2, label: BODY, length: 0.02207545254900253, volume: 0.029803145276586382,
  height: 0.7728310502283104}
- {id: 3, label: HEAD, length: 0.09350870582729999, volume: 0.12361156933905201, height: 0.8972602739726028}
- {id: 4, label: LEG_B, length: 0.13998828537647415, volume: 0.0673045199604091, height: 0.12666269604923563}
- {id: 5, label: LEG_A, length: 0.1295591123257538, volume: 0.059606290553172764,
  height: 0.11826484018264842}
- {id: 6, label: ARM_A, length: 0.18488429960047958, volume: 0.077422192895634, height: 0.7789324515824279}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
