id: syn-1421
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2349538675373729, volume: 0.09370219275879652, height: 0.8524621212121212}
- {id: 1, label: BODY_LEGS, length: 0.4102073895710758, volume: 0.7098419173890871,
  height: 0.3582386363636363}
- {id: 2, label: HEAD, length: 0.09327912822656048, volume: 0.10313615502294747, height: 0.8620833333333333}
- {id: 3, label: ARM_A, length: 0.22631133749562773, volume: 0.09217236104028556,
  height: 0.7122844827586207}
- {id: 4, label: UNLABELED, length: 0.03524827716936311, volume: 0.0011473737888832228,
  height: 0.5524999999999999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
