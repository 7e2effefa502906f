id: syn-2635
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16131334773683334, volume: 0.09528711965225349,
  height: 0.7498140710992117}
- {id: 1, label: BODY_LEGS, length: 0.16389982268571118, volume: 0.46682681308625024,
  height: 0.5903614457831325}
- {id: 2, label: UNLABELED, length: 0.015436693089189454, volume: 0.009036833676504232,
  height: 0.784471218206158}
- {id: 3, label: HEAD, length: 0.08631072635598222, volume: 0.11930908258979638, height: 0.9031419796834397}
- {id: 4, label: ARM_A, length: 0.20996060825472207, volume: 0.10798444291924045,
  height: 0.7604130808950086}
- {id: 5, label: LEG_A, length: 0.21283594648945467, volume: 0.10809883321894304,
  height: 0.1940735916639531}
- {id: 6, label: LEG_B, length: 0.15024285538810697, volume: 0.09345687485701212,
  height: 0.26506024096385544}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
