id: syn-2634
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20566996686161837, volume: 0.10279001468428782,
  height: 0.8262962962962962}
- {id: 1, label: HEAD, length: 0.07859694656217205, volume: 0.11422278162366269, height: 0.9137777777777777}
- {id: 2, label: BODY_LEGS, length: 0.1742133911911187, volume: 0.5038808474931824,
  height: 0.5803921568627451}
- {id: 3, label: ARM_A, length: 0.1941524622361216, volume: 0.09240612544577304, height: 0.6909803921568627}
- {id: 4, label: LEG_A, length: 0.15214402367207616, volume: 0.09230123767568703,
  height: 0.16208333333333333}
- {id: 5, label: LEG_A, length: 0.024201801902866752, volume: 0.01720159429410531,
  height: 0.3333333333333333}
- {id: 6, label: UNLABELED, length: 0.03121785462588191, volume: 0.00776169498636459,
  height: 0.2733333333333333}
- {id: 7, label: LEG_B, length: 0.1398035529481444, volume: 0.06943570379693728, height: 0.13238095238095238}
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
- [5, 6]
- [5, 7]
- [6, 7]
