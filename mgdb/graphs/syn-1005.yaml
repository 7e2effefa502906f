id: syn-1005
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.21806180613701467, volume: 0.0999821619693186, height: 0.8595890410958905}
- {id: 1, label: BODY, length: 0.08554301742947044, volume: 0.032197645379950054,
  height: 0.7602739726027397}
- {id: 2, label: BODY_LEGS, length: 0.3541752022917678, volume: 0.63547984302533,
  height: 0.3635029354207436}
- {id: 3, label: HEAD, length: 0.12415816800473241, volume: 0.1337852301105958, height: 0.882800608828006}
- {id: 4, label: ARM_A, length: 0.21806180613701467, volume: 0.09855511951480556,
  height: 0.8595890410958905}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
